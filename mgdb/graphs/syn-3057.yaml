id: syn-3057
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18914685065281417, volume: 0.09902669222828492,
  height: 0.6742112482853224}
- {id: 1, label: BODY, length: 0.08731409886226583, volume: 0.20373101312490782, height: 0.6730681298582534}
- {id: 2, label: LEG_B, length: 0.24995240239866218, volume: 0.2594750036867719, height: 0.27786351165980794}
- {id: 3, label: HEAD, length: 0.07987324607131674, volume: 0.12048370446836751, height: 0.9005083514887436}
- {id: 4, label: ARM_A, length: 0.13806087884997742, volume: 0.10204984515558178,
  height: 0.717530864197531}
- {id: 5, label: LEG_A, length: 0.2556525231649636, volume: 0.21523374133608614, height: 0.2616108171663727}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
