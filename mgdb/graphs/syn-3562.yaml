id: syn-3562
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.04848513464084734, volume: 0.03901178167828805,
  height: 0.7253333333333333}
- {id: 1, label: ARM_B, length: 0.1640786889029472, volume: 0.13284443375811492, height: 0.6899047619047619}
- {id: 2, label: BODY, length: 0.020250138626593608, volume: 0.013765328203895168,
  height: 0.7555555555555555}
- {id: 3, label: LEG_B, length: 0.21462762874512997, volume: 0.20744169271459487,
  height: 0.2506060606060606}
- {id: 4, label: UNLABELED, length: 0.008616339665676495, volume: 0.004568405866794903,
  height: 0.5111111111111111}
- {id: 5, label: LOWBODY, length: 0.07046225620962424, volume: 0.13566963212310654,
  height: 0.6213888888888889}
- {id: 6, label: HEAD, length: 0.09152517188688337, volume: 0.12989901418610242, height: 0.8790643274853799}
- {id: 7, label: LEG_A, length: 0.21219558828870078, volume: 0.23990141861024286,
  height: 0.2763888888888889}
- {id: 8, label: ARM_A, length: 0.1697590530335971, volume: 0.09689829285886031, height: 0.8236636636636635}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
