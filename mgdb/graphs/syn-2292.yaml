id: syn-2292
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_C, length: 0.2720087800337965, volume: 0.20147580120089706, height: 0.7573529411764703}
- {id: 1, label: LEG_B, length: 0.215666660151506, volume: 0.2233957896259857, height: 0.27246732026143794}
- {id: 2, label: LOWBODY, length: 0.05303688620765972, volume: 0.05787455689792375,
  height: 0.6470588235294118}
- {id: 3, label: BODY, length: 0.05240193525196754, volume: 0.03479707733487666, height: 0.8355614973262032}
- {id: 4, label: LOWBODY, length: 0.06309889224891131, volume: 0.10735730304564857,
  height: 0.5808823529411765}
- {id: 5, label: LOWBODY, length: 0.03256826386870985, volume: 0.02300513636692469,
  height: 0.707983193277311}
- {id: 6, label: UNLABELED, length: 0.014993447680738532, volume: 0.004919337336323519,
  height: 0.7892156862745098}
- {id: 7, label: HEAD, length: 0.06722344075755338, volume: 0.1249366997033929, height: 0.9044117647058825}
- {id: 8, label: LEG_A, length: 0.2290016937991571, volume: 0.2222382984880272, height: 0.2657563025210084}
edges:
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [6, 7]
