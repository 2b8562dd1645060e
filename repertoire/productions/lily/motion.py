#!/usr/bin/env python3
"""Lily's motion besides her expressions — hair that sways after her head, the head turning and
nodding, breath, a shrug, earrings and bow swinging, blushes, tears in the sadness, sweat in the
fear, a puff of the cheeks in the anger and her tongue at the end — added to the channels of her
expressions (EXPRESSIONS.ctanim, from `chartoon express`) into OUT.ctanim.
    python3 motion.py EXPRESSIONS.ctanim OUT.ctanim"""
import math
import sys
import xml.etree.ElementTree as ET

END = 32.5
RATE = 10  # knots a second for what is smooth

tree = ET.parse(sys.argv[1])
root = tree.getroot()
root.set('name', 'Lily')
channels = {}

def keys(pid, pts):
    channels[pid] = [(round(t, 3), round(v, 4)) for t, v in pts]

def wave(pid, f, t0=0, t1=END):
    n = int((t1 - t0) * RATE)
    keys(pid, [(t0 + i / RATE, f(t0 + i / RATE)) for i in range(n + 1)])

def smooth(points):
    """Key values with smooth (cosine) easing between them, sampled."""
    def f(t):
        for (a, va), (b, vb) in zip(points, points[1:]):
            if a <= t <= b:
                u = (t - a) / (b - a)
                return va + (vb - va) * (1 - math.cos(math.pi * u)) / 2
        return points[-1][1] if t > points[-1][0] else points[0][1]
    return f

turn = smooth([(0, 0), (3, 0.25), (6.6, 0.45), (8, 0), (11, -0.35), (14, 0), (18, 0.3), (21, -0.25), (24, 0), (28, 0.2), (32.5, 0)])
nod = smooth([(0, 0), (2, -0.2), (4.5, -0.4), (6, 0), (10, 0.45), (12.5, 0.2), (14, -0.1), (17, -0.3), (20, 0.2), (22, 0), (25, -0.15), (32.5, 0)])
wave('head.turn', turn)
wave('head.nod', nod)
wave('breathe', lambda t: 0.5 - 0.5 * math.cos(2 * math.pi * t / 4.2))
keys('shoulders.shrug', [(0, 0), (16.8, 0), (17.3, 1), (18.6, 1), (19.2, 0), (END, 0)])
# Hair lags the head: each lock sways against the turn's speed, with a breeze on top.
dt = 0.1
def speed(f, t): return (f(t + dt) - f(t - dt)) / (2 * dt)
for i in range(1, 25):
    phase = i * 0.7
    lag = 0.15 + 0.02 * (i % 5)
    wave(f'lock{i:02d}.lock.sway', lambda t, p=phase, l=lag: max(-1, min(1, -1.4 * speed(turn, t - l) + 0.18 * math.sin(2 * math.pi * t / 3.1 + p))))
    wave(f'lock{i:02d}.lock.lift', lambda t, p=phase: max(-1, min(1, 0.9 * speed(nod, t - 0.12) + 0.1 * math.sin(2 * math.pi * t / 2.3 + p))))
for side, s in (('left.', 1), ('right.', -1)):
    wave(side + 'earring.swing', lambda t, s=s: max(-1, min(1, -1.6 * speed(turn, t - 0.2) * s)))
    wave(side + 'earring.bob', lambda t: max(-1, min(1, 1.2 * speed(nod, t - 0.15))))
    keys(side + 'cheek.blush', [(0, 0), (0.5, 0), (1.2, 0.8), (3.2, 0.8), (4, 0), (24.2, 0), (25, 1), (28, 1), (29, 0.4), (END, 0.4)])
    keys(side + 'cheek.puff', [(0, 0), (13.4, 0), (13.8, 1), (14.8, 1), (15.2, 0), (END, 0)])
keys('left.tear.flow', [(0, 0), (9.2, 0), (11.8, 1), (11.9, 0), (END, 0)])
keys('right.tear.flow', [(0, 0), (9.8, 0), (12.2, 1), (12.3, 0), (END, 0)])
keys('sweat', [(0, 0), (17, 0), (17.2, 0.1), (19.2, 1), (19.3, 0), (END, 0)])
keys('tongue.out', [(0, 0), (31.2, 0), (31.5, 1), (32.1, 1), (32.4, 0), (END, 0)])
keys('tongue.side', [(0, 0), (31.4, 0), (31.7, 0.6), (32.0, -0.4), (32.3, 0), (END, 0)])
wave('bow.flap', lambda t: max(-1, min(1, -1.2 * speed(nod, t - 0.1) + 0.2 * math.sin(2 * math.pi * t / 1.7))))
wave('bow.bob', lambda t: max(-1, min(1, 1.0 * speed(nod, t - 0.05))))
keys('freckles', [(0, 0.4), (24, 0.4), (25.5, 0.9), (END, 0.9)])

taken = {c.get('param') for c in root.findall('channel')}
for pid, pts in channels.items():
    if pid in taken:
        sys.exit(f'motion.py: {pid} is already an expression\'s channel')
    c = ET.SubElement(root, 'channel', {'param': pid})
    for t, v in pts:
        ET.SubElement(c, 'knot', {'t': f'{t:g}', 'v': f'{v:g}'})
root.set('duration', f'{END:g}')
ET.indent(tree, '  ')
tree.write(sys.argv[2], encoding='utf-8', xml_declaration=True)
