id: syn-2556
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.2178571612061928, volume: 0.2008394543546695, height: 0.25280112044817926}
- {id: 1, label: ARM_B, length: 0.1915611740440292, volume: 0.1411332633788038, height: 0.7243716931216931}
- {id: 2, label: LOWBODY, length: 0.01728347415634662, volume: 0.021720881427072406,
  height: 0.5654761904761905}
- {id: 3, label: BODY, length: 0.06826366653259781, volume: 0.17313746065057714, height: 0.6796218487394958}
- {id: 4, label: HEAD, length: 0.07454287630555194, volume: 0.10954879328436519, height: 0.9037114845938377}
- {id: 5, label: LOWBODY, length: 0.01728347415634662, volume: 0.018677859391395595,
  height: 0.5654761904761905}
- {id: 6, label: ARM_A, length: 0.19535101239274213, volume: 0.14281217208814273,
  height: 0.7263513513513513}
- {id: 7, label: LEG_A, length: 0.2178571612061928, volume: 0.1921301154249738, height: 0.25280112044817926}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
