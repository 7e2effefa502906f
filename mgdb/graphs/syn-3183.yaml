id: syn-3183
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.027318754698048807, volume: 0.0024911300671850226,
  height: 0.9197530864197532}
- {id: 1, label: ARM_B, length: 0.15915291601298817, volume: 0.09919226994791273,
  height: 0.8680555555555556}
- {id: 2, label: UNLABELED, length: 0.01928040859910583, volume: 0.0010568430588057671,
  height: 0.9135802469135803}
- {id: 3, label: LEG_B, length: 0.24213645279433352, volume: 0.24662187665131724,
  height: 0.26699588477366254}
- {id: 4, label: BODY, length: 0.08051722477392287, volume: 0.19838453989582547, height: 0.6723822588020119}
- {id: 5, label: UNLABELED, length: 0.012223188472055505, volume: 0.003774439495734883,
  height: 0.7901234567901235}
- {id: 6, label: HEAD, length: 0.07589383143419721, volume: 0.1223673284517249, height: 0.9012345679012346}
- {id: 7, label: LEG_A, length: 0.2338698404454567, volume: 0.2324299841473541, height: 0.27195517030032396}
- {id: 8, label: ARM_A, length: 0.1496073827698914, volume: 0.09368158828413979, height: 0.6862494678586633}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
