id: syn-1176
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: walk_r
nodes:
- {id: 0, label: LOWARM_A, length: 0.07785155114434515, volume: 0.014334045584045585,
  height: 0.6135416666666667}
- {id: 1, label: UNLABELED, length: 0.014334226808197835, volume: 0.004095441595441595,
  height: 0.7378472222222221}
- {id: 2, label: ARM_B, length: 0.05210304792485055, volume: 0.0625, height: 0.8049768518518519}
- {id: 3, label: UNLABELED, length: 0.05106539533367306, volume: 0.004629629629629629,
  height: 0.7476851851851851}
- {id: 4, label: BODY, length: 0.01890416579386528, volume: 0.029647435897435896,
  height: 0.7721354166666666}
- {id: 5, label: HEAD, length: 0.06708196423405653, volume: 0.12508903133903132, height: 0.8984374999999999}
- {id: 6, label: LEG_B, length: 0.22758185202570214, volume: 0.24768518518518517,
  height: 0.27972560975609756}
- {id: 7, label: LOWBODY, length: 0.05981986381207995, volume: 0.1629273504273504,
  height: 0.6493055555555555}
- {id: 8, label: LEG_A, length: 0.2207375096347701, volume: 0.23896011396011396, height: 0.3013392857142856}
- {id: 9, label: ARM_A, length: 0.15535387109675258, volume: 0.10550213675213675,
  height: 0.8450520833333334}
- {id: 10, label: UNLABELED, length: 0.02357309694819834, volume: 0.0015135327635327634,
  height: 0.8520833333333332}
- {id: 11, label: UNLABELED, length: 0.03159345524350848, volume: 0.0031160968660968657,
  height: 0.848090277777778}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 7]
- [4, 9]
- [6, 7]
- [6, 8]
- [7, 8]
- [7, 9]
- [9, 10]
- [9, 11]
- [10, 11]
