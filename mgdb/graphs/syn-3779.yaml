id: syn-3779
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 870
nodes:
- {id: 0, label: ARM_B, length: 0.14482554662703112, volume: 0.08349590323839251,
  height: 0.7273429951690819}
- {id: 1, label: LEG_B, length: 0.21438354267811907, volume: 0.14644297047730526,
  height: 0.19039039039039032}
- {id: 2, label: BODY, length: 0.02337732472131585, volume: 0.0215892833918585, height: 0.782222222222222}
- {id: 3, label: HEAD, length: 0.08527411687917377, volume: 0.11327870984523346, height: 0.9063703703703703}
- {id: 4, label: BODY_LEGS, length: 0.14596320378379404, volume: 0.3727402783196775,
  height: 0.5996444444444444}
- {id: 5, label: LEG_A, length: 0.220523123923623, volume: 0.1504747041227728, height: 0.18538011695906428}
- {id: 6, label: ARM_A, length: 0.16565314138694323, volume: 0.11197815060476006,
  height: 0.72183908045977}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
