# render/ draws what core/ computes (plot widget, snake view, offscreen figures).
# It is empty until the workbench lands (issue 3).
