id: syn-1830
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1802402799396458, volume: 0.09865166359491705, height: 0.8461538461538458}
- {id: 1, label: BODY, length: 0.07514182020529998, volume: 0.1822679212338733, height: 0.654945054945055}
- {id: 2, label: HEAD, length: 0.10412739915185251, volume: 0.1243573576486565, height: 0.9216783216783215}
- {id: 3, label: LEG_B, length: 0.23644149630131536, volume: 0.2542438645843438, height: 0.27763864042933806}
- {id: 4, label: ARM_A, length: 0.18285511337641022, volume: 0.09855466097584635,
  height: 0.8461538461538458}
- {id: 5, label: LEG_A, length: 0.22119389102547615, volume: 0.241924531962363, height: 0.2908424908424908}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
