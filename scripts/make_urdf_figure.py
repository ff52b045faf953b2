#!/usr/bin/env python3
"""Draws docs/images/urdf-chain.svg, the figure of docs/conventions.md section 18: how gaittrust
reads a URDF chain (head link, fixed joints composed, movable joints, chassis points, camera axis).

Usage: python3 scripts/make_urdf_figure.py [OUT.svg]   (default docs/images/urdf-chain.svg)
"""
import math
import os
import sys

W, H = 860, 300
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.path.dirname(__file__), "..", "docs", "images", "urdf-chain.svg")

parts = []


def add(s):
    parts.append(s)


def text(x, y, s, size=13, anchor="middle", color="#222"):
    add(f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" text-anchor="{anchor}" '
        f'font-family="DejaVu Sans, sans-serif" fill="{color}">{s}</text>')


def arrow(x0, y0, x1, y1, color, width=2.5):
    add(f'<line x1="{x0:.1f}" y1="{y0:.1f}" x2="{x1:.1f}" y2="{y1:.1f}" stroke="{color}" '
        f'stroke-width="{width}" marker-end="url(#head-{color[1:]})"/>')


add(f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}">')
add('<defs>')
for c in ("#d9a400", "#444444"):
    add(f'<marker id="head-{c[1:]}" markerWidth="10" markerHeight="8" refX="9" refY="4" '
        f'orient="auto"><path d="M0,0 L10,4 L0,8 z" fill="{c}"/></marker>')
add('</defs>')
add(f'<rect width="{W}" height="{H}" fill="white"/>')

# The chain along a gentle wave, head on the left.
n_modules = 5
xs = [150 + 135 * k for k in range(n_modules)]
ys = [150 + 28 * math.sin(0.9 * k) for k in range(n_modules)]
# Dummy root without geometry, fixed to the head.
add('<rect x="22" y="40" width="90" height="34" rx="6" fill="none" stroke="#999" '
    'stroke-dasharray="5,4"/>')
text(67, 62, "root link", 12, color="#777")
text(67, 92, "(no geometry)", 11, color="#777")
add(f'<line x1="67" y1="74" x2="{xs[0] - 30:.1f}" y2="{ys[0] - 18:.1f}" stroke="#999" '
    'stroke-dasharray="4,3"/>')
text(70, 128, "fixed joint", 11, color="#777")
for k in range(n_modules):
    x, y = xs[k], ys[k]
    fill = "#cfe3f7" if k == 0 else "#e8eef5"
    add(f'<rect x="{x - 38:.1f}" y="{y - 20:.1f}" width="96" height="40" rx="8" fill="{fill}" '
        'stroke="#5a7da8"/>')
    # Fixed joints inside a module (connector in, body, connector out): composed.
    for f in (0.33, 0.66):
        add(f'<rect x="{x - 38 + 96 * f - 3:.1f}" y="{y - 3:.1f}" width="6" height="6" '
            'fill="#999"/>')
    # The link origin: a chassis point.
    add(f'<circle cx="{x - 38:.1f}" cy="{y:.1f}" r="6" fill="#c0392b"/>')
    label = "p0 (head link origin)" if k == 0 else f"p{k}"
    text(x - 38, y + 40 if k else y + 44, label, 12, color="#c0392b")
    if k + 1 < n_modules:
        # The movable joint to the next module: its child link's origin is the next point.
        jx, jy = xs[k + 1] - 38, ys[k + 1]
        add(f'<line x1="{x + 58:.1f}" y1="{y:.1f}" x2="{jx:.1f}" y2="{jy:.1f}" stroke="#5a7da8" '
            'stroke-width="3"/>')
        add(f'<circle cx="{jx:.1f}" cy="{jy:.1f}" r="11" fill="none" stroke="#2c3e50" '
            'stroke-width="2"/>')
        text(jx, jy - 26, f"joint {k}", 12, color="#2c3e50")
text(xs[-1] + 40, ys[-1] - 30, "... tip", 12, color="#555")
# Camera: out of the head, from the first joint toward the head origin.
hx, hy = xs[0] - 38, ys[0]
arrow(hx, hy, hx - 100, hy + 12, "#d9a400", 3)
text(hx - 70, hy + 40, "camera axis", 12, color="#b38600")
text(hx - 70, hy + 55, "(default: out of the head)", 11, color="#b38600")
# Chassis long axis x toward the head.
cx = sum(x - 38 for x in xs) / n_modules
cy = sum(ys) / n_modules
arrow(cx + 120, cy + 85, cx - 60, cy + 85, "#444444", 2)
text(cx + 30, cy + 105, "chassis x: principal axis of p0..pN, toward p0", 12, color="#444")
text(W / 2, 24, "gait joint j drives the j-th movable joint from the head; "
     "q_j = sign_j alpha_j + offset_j", 13)
add('</svg>')
os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
with open(out, "w") as f:
    f.write("\n".join(parts) + "\n")
print(out)
