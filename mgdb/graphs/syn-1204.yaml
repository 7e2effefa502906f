id: syn-1204
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02866168995657313, volume: 0.0007698887938408897,
  height: 0.7999999999999999}
- {id: 1, label: ARM_B, length: 0.18451408467920377, volume: 0.10325064157399486,
  height: 0.6518026565464894}
- {id: 2, label: BODY, length: 0.07842281811864957, volume: 0.15055603079555174, height: 0.4852941176470588}
- {id: 3, label: LEG_B, length: 0.212736792433823, volume: 0.22232677502138581, height: 0.19453781512605048}
- {id: 4, label: UNLABELED, length: 0.012883135646311264, volume: 0.006244653550042771,
  height: 0.6029411764705882}
- {id: 5, label: HEAD, length: 0.0855306020524125, volume: 0.11804961505560307, height: 0.7205882352941178}
- {id: 6, label: ARM_A, length: 0.16050374219439686, volume: 0.09563729683490163,
  height: 0.8088235294117647}
- {id: 7, label: LEG_A, length: 0.23674713491862992, volume: 0.3031650983746792, height: 0.21266968325791857}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
