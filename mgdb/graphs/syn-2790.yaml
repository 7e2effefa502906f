id: syn-2790
topology: ARM+BODY+HEAD+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r+arms_forward+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.17836233472877153, volume: 0.13702592671952002,
  height: 0.9128775834658187}
- {id: 1, label: HEAD, length: 0.030521245664039874, volume: 0.01274908935076066,
  height: 0.9313725490196079}
- {id: 2, label: BODY, length: 0.013496948329087719, volume: 0.010606385258195843,
  height: 0.7751633986928106}
- {id: 3, label: HEAD, length: 0.0642767179898225, volume: 0.055817441611313474, height: 0.8705882352941178}
- {id: 4, label: LOWBODY, length: 0.07575372761604972, volume: 0.19134347546603814,
  height: 0.659284890426759}
- {id: 5, label: LEG_B, length: 0.2274381046615234, volume: 0.25348189415041783, height: 0.3979084967320261}
- {id: 6, label: LEG_A, length: 0.24526227268303544, volume: 0.24726805228197987,
  height: 0.26104328523862375}
- {id: 7, label: ARM_A, length: 0.1648886483276699, volume: 0.09170773516177415, height: 0.82375350140056}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
