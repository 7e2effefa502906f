id: syn-1871
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.2336173123775111, volume: 0.24010667584308326, height: 0.27951388888888895}
- {id: 1, label: ARM_C, length: 0.3132392296094676, volume: 0.19846868547832072, height: 0.8242556281771968}
- {id: 2, label: LOWBODY, length: 0.0584120121303279, volume: 0.0733826565726084,
  height: 0.609006734006734}
- {id: 3, label: BODY, length: 0.06428943732642006, volume: 0.1169993117687543, height: 0.6848290598290597}
- {id: 4, label: HEAD, length: 0.09764178794492222, volume: 0.1291293874741913, height: 0.9337231968810915}
- {id: 5, label: LEG_A, length: 0.2328002206113511, volume: 0.24191328286304195, height: 0.27899029982363316}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
