id: syn-3103
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_C, length: 0.28015198402685915, volume: 0.1954340555474771, height: 0.7938504542278126}
- {id: 1, label: LEG_B, length: 0.23316839198406974, volume: 0.23774901846735494,
  height: 0.2780349794238683}
- {id: 2, label: LOWBODY, length: 0.04935831831752559, volume: 0.04231496291987785,
  height: 0.6944444444444445}
- {id: 3, label: BODY, length: 0.04088976972609493, volume: 0.027628326305074887,
  height: 0.8484848484848485}
- {id: 4, label: LOWBODY, length: 0.03800504749205621, volume: 0.0561291260724153,
  height: 0.7421124828532235}
- {id: 5, label: UNLABELED, length: 0.012892584006231462, volume: 0.004944016286171296,
  height: 0.823045267489712}
- {id: 6, label: HEAD, length: 0.05534648645333397, volume: 0.10564199505598372, height: 0.9197530864197532}
- {id: 7, label: LOWBODY, length: 0.04558216788911758, volume: 0.09408172168096554,
  height: 0.6296296296296297}
- {id: 8, label: LEG_A, length: 0.24460525010471135, volume: 0.23607677766467938,
  height: 0.2730573710965868}
edges:
- [0, 4]
- [0, 5]
- [1, 7]
- [1, 8]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [7, 8]
