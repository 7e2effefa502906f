id: syn-3719
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: BODY_ARM, length: 0.08053976890955025, volume: 0.18063643315099112,
  height: 0.5757575757575758}
- {id: 1, label: LEG_B, length: 0.24432546378533454, volume: 0.26463149226516086,
  height: 0.24170274170274167}
- {id: 2, label: HEAD_UPARM, length: 0.10271693728209003, volume: 0.1371684018587142,
  height: 0.8181818181818181}
- {id: 3, label: LEG_A, length: 0.25149280440216193, volume: 0.2624551496970767, height: 0.24134199134199133}
- {id: 4, label: LOWARM_A, length: 0.09879569371264744, volume: 0.021057584847950124,
  height: 0.9099821746880572}
- {id: 5, label: ARM_A, length: 0.11683809596676738, volume: 0.09052408681842244,
  height: 0.7861952861952863}
- {id: 6, label: HEAD_UPARM, length: 0.10529123594144843, volume: 0.043526851361684604,
  height: 0.9663299663299665}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [4, 5]
- [4, 6]
- [5, 6]
