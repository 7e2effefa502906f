id: syn-2899
topology: ARM+BODY+HEAD+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.16417253135895254, volume: 0.09274800946847428,
  height: 0.82375350140056}
- {id: 1, label: LEG_B, length: 0.2221981014241174, volume: 0.24661071659134923, height: 0.4423863162286189}
- {id: 2, label: HEAD, length: 0.0650967957622508, volume: 0.06036152356358941, height: 0.8705882352941177}
- {id: 3, label: HEAD_UPARM, length: 0.18063797963915168, volume: 0.13546374004734235,
  height: 0.912877583465819}
- {id: 4, label: BODY, length: 0.07214469518026025, volume: 0.18624919302775983, height: 0.6647058823529413}
- {id: 5, label: HEAD, length: 0.03091065252765516, volume: 0.012588766946417043,
  height: 0.9313725490196079}
- {id: 6, label: UNLABELED, length: 0.013669149830135905, volume: 0.008715300193673338,
  height: 0.7751633986928105}
- {id: 7, label: LEG_A, length: 0.2511700942774762, volume: 0.25726275016139444, height: 0.26111727709951904}
edges:
- [0, 4]
- [0, 6]
- [1, 4]
- [1, 7]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
