id: syn-1375
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 1
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17350742367072783, volume: 0.14727442356390777,
  height: 0.7649344341913551}
- {id: 1, label: LEG_B, length: 0.22945073141764366, volume: 0.20658403305344528,
  height: 0.28408750374587943}
- {id: 2, label: UNLABELED, length: 0.012019315903968543, volume: 0.007197121151539385,
  height: 0.6197183098591549}
- {id: 3, label: LOWBODY, length: 0.07648736034380199, volume: 0.16153538584566174,
  height: 0.7253521126760564}
- {id: 4, label: HEAD, length: 0.07305698696933906, volume: 0.11555377848860457, height: 0.9371614301191767}
- {id: 5, label: BODY, length: 0.018028973855952826, volume: 0.02065840330534453,
  height: 0.8380281690140845}
- {id: 6, label: LOWBODY, length: 0.01626878579442828, volume: 0.016926562708250034,
  height: 0.6197183098591549}
- {id: 7, label: ARM_A, length: 0.17877354055706568, volume: 0.12741570038651207,
  height: 0.7841890049977281}
- {id: 8, label: LEG_A, length: 0.22240688148707208, volume: 0.19685459149673465,
  height: 0.31690140845070425}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 7]
- [6, 8]
- [7, 8]
