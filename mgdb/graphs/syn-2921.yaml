id: syn-2921
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.28663619712090604, volume: 0.2617910447761194, height: 0.24558423913043476}
- {id: 1, label: BODY_ARM, length: 0.08069568498327086, volume: 0.2165174129353234,
  height: 0.6018880208333333}
- {id: 2, label: HEAD_UPARM, length: 0.101980438613937, volume: 0.16218905472636816,
  height: 0.8666087962962964}
- {id: 3, label: BODY, length: 0.02415110740860357, volume: 0.022786069651741292,
  height: 0.46354166666666663}
- {id: 4, label: ARM_A, length: 0.2369221496694529, volume: 0.1445771144278607, height: 0.6705357142857143}
- {id: 5, label: LEG_A, length: 0.26961442220382964, volume: 0.19213930348258706,
  height: 0.22495039682539683}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
