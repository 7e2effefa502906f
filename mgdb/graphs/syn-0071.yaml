id: syn-0071
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1666321390238911, volume: 0.08789712556732224, height: 0.6797839506172839}
- {id: 1, label: BODY, length: 0.018039683992967372, volume: 0.02465960665658094,
  height: 0.7993827160493828}
- {id: 2, label: HEAD, length: 0.08434884715542654, volume: 0.12057488653555219, height: 0.9090608465608467}
- {id: 3, label: LOWBODY, length: 0.09366668615013152, volume: 0.20393343419062027,
  height: 0.6877893518518517}
- {id: 4, label: ARM_A, length: 0.1397044945976013, volume: 0.09485627836611195, height: 0.8078703703703706}
- {id: 5, label: LEG_B, length: 0.2533421284817495, volume: 0.24039334341906204, height: 0.28592995169082114}
- {id: 6, label: LEG_A, length: 0.2442660205982326, volume: 0.22768532526475038, height: 0.27932098765432095}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
