id: syn-0616
topology: ARM*2+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2509706547320329, volume: 0.12957684718263537, height: 0.9032258064516133}
- {id: 1, label: BODY_LEGS, length: 0.3915048371902436, volume: 0.6682745012058758,
  height: 0.36090395480225984}
- {id: 2, label: HEAD, length: 0.10655385334569058, volume: 0.07980705985529489, height: 0.8657777777777779}
- {id: 3, label: ARM_A, length: 0.2509706547320329, volume: 0.12234159175619382, height: 0.9032258064516133}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
