id: syn-2465
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.18622769087149615, volume: 0.1648924122310306, height: 0.5432098765432098}
- {id: 1, label: BODY, length: 0.0780352980021676, volume: 0.15228388070970178, height: 0.5300411522633746}
- {id: 2, label: UNLABELED, length: 0.01345121052453214, volume: 0.006342015855039638,
  height: 0.6296296296296297}
- {id: 3, label: HEAD, length: 0.08591483469710276, volume: 0.12080030200075502, height: 0.7337962962962963}
- {id: 4, label: ARM_A, length: 0.1885011633197711, volume: 0.09950924877312195, height: 0.8314043209876544}
- {id: 5, label: LEG_B, length: 0.21705581981984434, volume: 0.21389203473008686,
  height: 0.2339005672339005}
- {id: 6, label: LEG_A, length: 0.23081398276508586, volume: 0.2422801057002643, height: 0.22339800117577893}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
