id: syn-0803
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.1588259616754641, volume: 0.10137016820764173, height: 0.8010366826156301}
- {id: 1, label: LEG_B, length: 0.24148921026017064, volume: 0.24473654895844932,
  height: 0.26511758118700995}
- {id: 2, label: BODY, length: 0.07096468278501947, volume: 0.18558538487245183, height: 0.6521381578947368}
- {id: 3, label: HEAD, length: 0.06913687927115099, volume: 0.07162749248078422, height: 0.8615288220551378}
- {id: 4, label: LEG_A, length: 0.2449343205764074, volume: 0.23426534476996766, height: 0.2648376259798431}
- {id: 5, label: HEAD, length: 0.03706820385836647, volume: 0.01927147153837585, height: 0.9317042606516289}
- {id: 6, label: ARM_A, length: 0.17758074157342088, volume: 0.14314358917232925,
  height: 0.9018109790605549}
edges:
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
- [5, 6]
