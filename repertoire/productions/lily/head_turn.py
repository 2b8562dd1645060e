#!/usr/bin/env python3
"""Gives Lily her head turn, nod, breath and shrug: parameters added to the face,
and translations (a scale for the breath) added to each top-level component by what it is, the
parts nearer the viewer moving further (the nose most, the hair behind least): a turn drawn by
translation and scale, as the paper's faces turned.  python3 head_turn.py lily.ctface"""
import sys
import xml.etree.ElementTree as ET

path = sys.argv[1]
tree = ET.parse(path)
root = tree.getroot()
params = root.find('parameters')
for pid, label, lo, neu, hi in [('head.turn', 'Head turn right', -1, 0, 1), ('head.nod', 'Head nod down', -1, 0, 1),
                                ('breathe', 'Breathe in', 0, 0, 1), ('shoulders.shrug', 'Shrug', 0, 0, 1)]:
    ET.SubElement(params, 'parameter', {'id': pid, 'label': label, 'group': 'head', 'min': str(lo), 'neutral': str(neu), 'max': str(hi)})

def depth(cid):
    """How far a part moves with a turn (x) and a nod (y), in drawing units."""
    if cid == 'hair.back': return 6, 4
    if cid == 'head': return 10, 6
    if cid.endswith('ears-round') or cid.endswith('lily-earring'): return -12, 5
    if cid == 'noses-button': return 30, 15
    if cid.startswith('lock'):
        n = int(cid[4:6])
        return (22, 13) if n <= 10 else (12, 8)
    return 24, 14  # eyes, brows, cheeks, mouth, tongue, tears, sweat

for comp in root.find('components'):
    cid = comp.get('id')
    if cid in ('shoulders', 'neck'):
        beh = comp.find('behaviours') or ET.SubElement(comp, 'behaviours')
        ET.SubElement(beh, 'translate', {'axis': 'y', 'param': 'shoulders.shrug', 'at-min': '0', 'at-max': '-18'})
        if cid == 'shoulders':
            ET.SubElement(beh, 'scale', {'axis': 'y', 'param': 'breathe', 'at-min': '1', 'at-max': '1.06'})
            ET.SubElement(beh, 'anchor', {'x': '250', 'y': '600'})
        continue
    # A translation is on screen, a mirrored composite's (insert --flip h) too: both eyes move
    # the same way.
    dx, dy = depth(cid)
    beh = comp.find('behaviours')
    if beh is None:
        beh = ET.Element('behaviours')
        i = list(comp).index(comp.find('style')) + 1 if comp.find('style') is not None else 0
        comp.insert(i, beh)
    ET.SubElement(beh, 'translate', {'axis': 'x', 'param': 'head.turn', 'at-min': str(-dx), 'at-max': str(dx)})
    ET.SubElement(beh, 'translate', {'axis': 'y', 'param': 'head.nod', 'at-min': str(-dy), 'at-max': str(dy)})
ET.indent(tree, '  ')
tree.write(path, encoding='utf-8', xml_declaration=True)
