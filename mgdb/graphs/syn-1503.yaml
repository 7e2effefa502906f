id: syn-1503
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.12840447405174094, volume: 0.06645529486366518,
  height: 0.13240857503152587}
- {id: 1, label: ARM_B, length: 0.20060300411831342, volume: 0.1046290424857324, height: 0.560928961748634}
- {id: 2, label: LEG_A, length: 0.10048983040199838, volume: 0.18097653772986685,
  height: 0.38797814207650266}
- {id: 3, label: HEAD, length: 0.08369817134742935, volume: 0.10741915028535193, height: 0.8755122950819674}
- {id: 4, label: BODY, length: 0.08025168808477412, volume: 0.19733671528218136, height: 0.5835040983606556}
- {id: 5, label: LEG_A, length: 0.2321305289894093, volume: 0.24071020925808498, height: 0.23484559664506288}
- {id: 6, label: ARM_A, length: 0.17442230300633466, volume: 0.10247305009511731,
  height: 0.7852459016393443}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
