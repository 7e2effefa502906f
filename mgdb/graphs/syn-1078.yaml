id: syn-1078
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+t_pose+a_pose+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: t_pose
  left_arm_pose: a_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.03690532682201344, volume: 0.003491010647582475,
  height: 0.9667318982387476}
- {id: 1, label: ARM_B, length: 0.14977351182277635, volume: 0.0991447023913423, height: 0.884830035514967}
- {id: 2, label: UNLABELED, length: 0.018945967589206057, volume: 0.000698202129516495,
  height: 0.958904109589041}
- {id: 3, label: BODY, length: 0.06765451677998509, volume: 0.1927037877465526, height: 0.6643835616438356}
- {id: 4, label: LEG_B, length: 0.23638482369141575, volume: 0.24035608308605338,
  height: 0.2567004169148302}
- {id: 5, label: UNLABELED, length: 0.013104950094679466, volume: 0.005149240705184151,
  height: 0.7808219178082191}
- {id: 6, label: HEAD, length: 0.08004482445958887, volume: 0.12445452958631523, height: 0.903303787268332}
- {id: 7, label: LEG_A, length: 0.23333565548050123, volume: 0.23040670274044334,
  height: 0.2567004169148302}
- {id: 8, label: ARM_A, length: 0.16385042325983376, volume: 0.10359574096700994,
  height: 0.7397260273972603}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
