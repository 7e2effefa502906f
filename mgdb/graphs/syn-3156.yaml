id: syn-3156
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r+arms_forward+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.18922958261595826, volume: 0.14869070208728652,
  height: 0.904936760505916}
- {id: 1, label: HEAD, length: 0.04203105565542202, volume: 0.018823529411764708,
  height: 0.9254952627045651}
- {id: 2, label: LEG_B, length: 0.20491822256077757, volume: 0.24182163187855787,
  height: 0.3986710963455149}
- {id: 3, label: HEAD, length: 0.06481545167245727, volume: 0.0618595825426945, height: 0.8607235142118864}
- {id: 4, label: BODY, length: 0.07011507940609955, volume: 0.17905123339658444, height: 0.6516187870497036}
- {id: 5, label: UNLABELED, length: 0.013240727951858173, volume: 0.004933586337760911,
  height: 0.7661498708010337}
- {id: 6, label: LEG_A, length: 0.23478375837844548, volume: 0.2486527514231499, height: 0.25844668714348396}
- {id: 7, label: ARM_A, length: 0.1808661217589817, volume: 0.09616698292220113, height: 0.8207626230882045}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
