id: syn-1234
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.040326350371736805, volume: 0.0034965034965034974,
  height: 0.9667318982387476}
- {id: 1, label: ARM_B, length: 0.15844006173478128, volume: 0.09396853146853149,
  height: 0.8868594622019281}
- {id: 2, label: UNLABELED, length: 0.020702207321414808, volume: 0.0006993006993006994,
  height: 0.958904109589041}
- {id: 3, label: LEG_B, length: 0.2582970547507861, volume: 0.24956293706293708, height: 0.2567004169148302}
- {id: 4, label: BODY, length: 0.02386108107896855, volume: 0.029720279720279727,
  height: 0.7671232876712328}
- {id: 5, label: HEAD_UPARM, length: 0.08746476225963533, volume: 0.16372377622377624,
  height: 0.903303787268332}
- {id: 6, label: LOWBODY, length: 0.07569594888421108, volume: 0.14361888111888113,
  height: 0.6506849315068493}
- {id: 7, label: LEG_A, length: 0.25540387906694967, volume: 0.22412587412587415,
  height: 0.2567004169148302}
- {id: 8, label: ARM_A, length: 0.07980865453151645, volume: 0.0910839160839161, height: 0.710502283105023}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [6, 7]
- [6, 8]
