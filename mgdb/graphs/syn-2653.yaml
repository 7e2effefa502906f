id: syn-2653
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.022041317391780432, volume: 0.0012176560121765602,
  height: 0.5325520833333333}
- {id: 1, label: ARM_B, length: 0.16732834254779672, volume: 0.09122272957889398,
  height: 0.6940553160919538}
- {id: 2, label: LEG_B, length: 0.2298502739897061, volume: 0.2628107559614409, height: 0.24558423913043476}
- {id: 3, label: HEAD, length: 0.07552976727376022, volume: 0.1041095890410959, height: 0.88134765625}
- {id: 4, label: BODY, length: 0.07001229506375498, volume: 0.19309994926433285, height: 0.60302734375}
- {id: 5, label: LEG_A, length: 0.23869537100370106, volume: 0.2489091831557585, height: 0.24524456521739127}
- {id: 6, label: ARM_A, length: 0.1745013153377201, volume: 0.09741248097412482, height: 0.6959201388888889}
- {id: 7, label: UNLABELED, length: 0.02204131739178044, volume: 0.0012176560121765602,
  height: 0.5325520833333333}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
