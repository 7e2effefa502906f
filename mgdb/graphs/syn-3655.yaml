id: syn-3655
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.1698311934672201, volume: 0.11062653562653563, height: 0.78714859437751}
- {id: 1, label: LEG_B, length: 0.24897320521987704, volume: 0.274017199017199, height: 0.2725517454433117}
- {id: 2, label: BODY, length: 0.06949595744663878, volume: 0.15694103194103193, height: 0.6749665327978581}
- {id: 3, label: HEAD, length: 0.08942827491676962, volume: 0.12340294840294841, height: 0.8909321496512366}
- {id: 4, label: ARM_A, length: 0.19052866198823676, volume: 0.10515970515970516,
  height: 0.8711512717536815}
- {id: 5, label: LEG_A, length: 0.20379584278551774, volume: 0.2291154791154791, height: 0.4576400841461082}
- {id: 6, label: UNLABELED, length: 0.013351949739774969, volume: 0.0002457002457002457,
  height: 0.9036144578313253}
- {id: 7, label: UNLABELED, length: 0.014594914435964902, volume: 0.0004914004914004914,
  height: 0.8945783132530122}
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
