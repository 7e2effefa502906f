id: syn-3736
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2464917040257639, volume: 0.2705511443250817, height: 0.24937996031746026}
- {id: 1, label: BODY_ARM, length: 0.07584135636382007, volume: 0.14893741242410086,
  height: 0.6011904761904762}
- {id: 2, label: HEAD_UPARM, length: 0.10512316962710713, volume: 0.17737038766931337,
  height: 0.8518229166666665}
- {id: 3, label: LOWARM_A, length: 0.030789504578861072, volume: 0.032695002335357305,
  height: 0.45729166666666676}
- {id: 4, label: BODY, length: 0.10614928641362012, volume: 0.051319476879962626,
  height: 0.6614583333333334}
- {id: 5, label: ARM_A, length: 0.10516437759975528, volume: 0.06457262961233068,
  height: 0.7521446078431372}
- {id: 6, label: LEG_A, length: 0.22287880881415711, volume: 0.1971041569360112, height: 0.22656249999999994}
- {id: 7, label: LOWARM_B, length: 0.10756179257691528, volume: 0.05744978981784212,
  height: 0.5625}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 7]
