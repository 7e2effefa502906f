id: syn-3590
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1676340840834871, volume: 0.10894825107810255, height: 0.7395555555555555}
- {id: 1, label: BODY, length: 0.08558578879818488, volume: 0.1575227599425012, height: 0.6274509803921569}
- {id: 2, label: HEAD, length: 0.09245973855171812, volume: 0.1394944896981313, height: 0.8792982456140349}
- {id: 3, label: LEG_B, length: 0.2544239264042246, volume: 0.25239578342117874, height: 0.26231884057971017}
- {id: 4, label: ARM_A, length: 0.1640850571486468, volume: 0.10876856732151415, height: 0.6318279569892473}
- {id: 5, label: LEG_A, length: 0.23581140501373843, volume: 0.23287014853857213,
  height: 0.27120567375886534}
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
