id: syn-0821
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16916951364376848, volume: 0.09885547576301616,
  height: 0.8708414872798436}
- {id: 1, label: LEG_B, length: 0.26582308224407836, volume: 0.259762118491921, height: 0.26997716894977175}
- {id: 2, label: BODY, length: 0.06721176725834407, volume: 0.15608168761220825, height: 0.6790606653620351}
- {id: 3, label: HEAD, length: 0.08389201389112856, volume: 0.11961400359066426, height: 0.896404109589041}
- {id: 4, label: LOWARM_A, length: 0.02384742987699274, volume: 0.033886894075403955,
  height: 0.5764840182648402}
- {id: 5, label: ARM_A, length: 0.18816086828273415, volume: 0.15170556552962297,
  height: 0.7411989983797319}
- {id: 6, label: LEG_A, length: 0.20189532480295375, volume: 0.18009425493716338,
  height: 0.44366284092311503}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
