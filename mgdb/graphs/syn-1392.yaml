id: syn-1392
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16739821762536383, volume: 0.09960056693725036,
  height: 0.7868852459016393}
- {id: 1, label: LEG_B, length: 0.22781490650678915, volume: 0.25525061203453164,
  height: 0.23484559664506288}
- {id: 2, label: LOWBODY, length: 0.045567870443660015, volume: 0.0438087875273805,
  height: 0.5069823922282939}
- {id: 3, label: LOWBODY, length: 0.014518988344426343, volume: 0.012240690632650434,
  height: 0.4772313296903461}
- {id: 4, label: BODY, length: 0.06753854059158257, volume: 0.14753253446720785, height: 0.6151444184231069}
- {id: 5, label: HEAD, length: 0.07872738889960315, volume: 0.10024481381265302, height: 0.8760245901639345}
- {id: 6, label: LEG_A, length: 0.23103586996321118, volume: 0.24236567452647856,
  height: 0.23484559664506288}
- {id: 7, label: ARM_A, length: 0.16739821762536378, volume: 0.09895632006184771,
  height: 0.7868852459016393}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
