id: syn-3558
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l+arms_forward+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
  left_arm_pose: arms_forward
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17182780110842763, volume: 0.11087801567224038,
  height: 0.78714859437751}
- {id: 1, label: LEG_B, length: 0.2519002399644918, volume: 0.2750046276300364, height: 0.2725517454433117}
- {id: 2, label: BODY, length: 0.06993165202725583, volume: 0.15092244092058987, height: 0.6749665327978581}
- {id: 3, label: HEAD, length: 0.09047963169872202, volume: 0.13167149996914915, height: 0.8909321496512366}
- {id: 4, label: ARM_A, length: 0.16546956402248408, volume: 0.09940149318195841,
  height: 0.8392319277108434}
- {id: 5, label: LEG_A, length: 0.20619175326959752, volume: 0.2305793792805578, height: 0.4576400841461082}
- {id: 6, label: UNLABELED, length: 0.04419935790902107, volume: 0.0015425433454680077,
  height: 0.8283132530120483}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
