id: syn-2845
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.17601806212199528, volume: 0.13941076003415886,
  height: 0.7323529411764707}
- {id: 1, label: BODY, length: 0.08075209862030058, volume: 0.18541844577284372, height: 0.6785714285714286}
- {id: 2, label: UNLABELED, length: 0.010915724195676386, volume: 0.005977796754910333,
  height: 0.5571428571428572}
- {id: 3, label: LEG_B, length: 0.23048588943239773, volume: 0.2053800170794193, height: 0.2675324675324675}
- {id: 4, label: UNLABELED, length: 0.010915724195676393, volume: 0.0071520068317677205,
  height: 0.7999999999999999}
- {id: 5, label: HEAD, length: 0.06455792408119342, volume: 0.10802732707087959, height: 0.9071428571428573}
- {id: 6, label: LEG_A, length: 0.22465889631285899, volume: 0.2588599487617421, height: 0.3035714285714286}
- {id: 7, label: ARM_A, length: 0.1774109796180451, volume: 0.08817250213492742, height: 0.8513513513513511}
- {id: 8, label: UNLABELED, length: 0.024284701421856108, volume: 0.0016011955593509821,
  height: 0.8514285714285714}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 7]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
- [4, 7]
- [7, 8]
