id: syn-1531
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+lunge_l+rest+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: lunge_l
  left_arm_pose: rest
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.24022734573523588, volume: 0.19583778014941303,
  height: 0.24149776709034698}
- {id: 1, label: ARM_B, length: 0.201181564409613, volume: 0.1555496264674493, height: 0.6870339685169842}
- {id: 2, label: BODY, length: 0.08093726850588688, volume: 0.1955709711846318, height: 0.6272007042253521}
- {id: 3, label: HEAD, length: 0.08387505848010328, volume: 0.11339381003201707, height: 0.8860811930405966}
- {id: 4, label: LEG_A, length: 0.23808839563889841, volume: 0.24346318036286016,
  height: 0.28553137003841234}
- {id: 5, label: ARM_A, length: 0.15569036723026242, volume: 0.09618463180362859,
  height: 0.7202816901408451}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
