id: syn-3290
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_r+head_on_shoulder_l+rest
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_A, length: 0.16011483957131026, volume: 0.11828667989126443,
  height: 0.7794967963744334}
- {id: 1, label: LEG_B, length: 0.26202022083640913, volume: 0.23701417970758945,
  height: 0.27417721518987337}
- {id: 2, label: BODY, length: 0.07974524194030547, volume: 0.19124237748879583, height: 0.6903422409751524}
- {id: 3, label: HEAD_UPARM, length: 0.2348586676582412, volume: 0.2135037837043568,
  height: 0.9469139436757925}
- {id: 4, label: LEG_A, length: 0.263261029993734, volume: 0.23995297920799355, height: 0.2850738396624472}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
