id: syn-3647
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19801803296328443, volume: 0.11016373185047884,
  height: 0.827190827190827}
- {id: 1, label: LEG_B, length: 0.24135208254356932, volume: 0.2752548656163114, height: 0.22850297850297846}
- {id: 2, label: BODY, length: 0.06736867143310751, volume: 0.15273401297497682, height: 0.5658810325476992}
- {id: 3, label: HEAD, length: 0.08391566037504725, volume: 0.12474513438368862, height: 0.746943115364168}
- {id: 4, label: ARM_A, length: 0.1846965391897903, volume: 0.10590052517763361, height: 0.7303591470258137}
- {id: 5, label: LEG_A, length: 0.1975576087658437, volume: 0.2304603027494594, height: 0.3836780503447169}
- {id: 6, label: UNLABELED, length: 0.01294324372321847, volume: 0.0002471424158171146,
  height: 0.7575757575757576}
- {id: 7, label: UNLABELED, length: 0.014148161006139102, volume: 0.0004942848316342293,
  height: 0.7500000000000001}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
