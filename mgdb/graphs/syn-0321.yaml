id: syn-0321
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l+kick_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
  left_arm_pose: kick_r
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17573823028557556, volume: 0.09096671949286846,
  height: 0.8778735632183909}
- {id: 1, label: LEG_B, length: 0.23213150516936207, volume: 0.2199683042789223, height: 0.26422764227642276}
- {id: 2, label: HEAD, length: 0.0810539831052607, volume: 0.11632329635499208, height: 0.8880718954248364}
- {id: 3, label: LEG_A, length: 0.24321319390034993, volume: 0.25277337559429475,
  height: 0.25966183574879215}
- {id: 4, label: BODY, length: 0.08492448189791599, volume: 0.22107765451664024, height: 0.6467013888888888}
- {id: 5, label: ARM_A, length: 0.1829386056415359, volume: 0.09889064976228208, height: 0.7894965277777777}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
