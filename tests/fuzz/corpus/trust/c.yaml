format: "gaittrust.trust/1"
gait: "slither"
sensor: "head_camera"
kind: "step"
rule:
  window: 0.02
  max_speed_deg_s: ~
  samples: 1000
default: 0
intervals:
  - begin: 0.10984594071050101
    end: 0.129845940710501
    trust: 1
  - begin: 0.6098459407105009
    end: 0.6298459407105009
    trust: 1
