id: syn-0037
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2304058598933818, volume: 0.2168879283729546, height: 0.20384883315917796}
- {id: 1, label: LOWBODY, length: 0.09085475169608859, volume: 0.22275393640012348,
  height: 0.5512733829163848}
- {id: 2, label: ARM_B, length: 0.15311295647056622, volume: 0.07919110836677987,
  height: 0.8390804597701149}
- {id: 3, label: LEG_A, length: 0.24513208396650762, volume: 0.25656066687249146,
  height: 0.23681809888706445}
- {id: 4, label: BODY, length: 0.018796527119664144, volume: 0.023155294844087678,
  height: 0.660919540229885}
- {id: 5, label: HEAD, length: 0.07229105433523571, volume: 0.10435319543068847, height: 0.7413793103448276}
- {id: 6, label: ARM_A, length: 0.189406766518556, volume: 0.09709786971287433, height: 0.759698275862069}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
