id: syn-2689
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02405586997825163, volume: 0.0015307238136890444,
  height: 0.8514285714285714}
- {id: 1, label: ARM_B, length: 0.17938446459027116, volume: 0.0935928274655587, height: 0.8527777777777779}
- {id: 2, label: LEG_B, length: 0.23372048560103145, volume: 0.2452438224360376, height: 0.2739682539682539}
- {id: 3, label: BODY, length: 0.08568508682181716, volume: 0.20533566586485896, height: 0.6722689075630253}
- {id: 4, label: HEAD, length: 0.06460551388768869, volume: 0.11535097310299584, height: 0.9061224489795919}
- {id: 5, label: LEG_A, length: 0.21433695677508194, volume: 0.24928930680078723,
  height: 0.29939209726443783}
- {id: 6, label: ARM_A, length: 0.1741557523676062, volume: 0.08801661928712005, height: 0.853174603174603}
- {id: 7, label: UNLABELED, length: 0.024055869978251643, volume: 0.0016400612289525476,
  height: 0.8514285714285714}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
