id: syn-0726
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.14662084933379416, volume: 0.0871876060160579, height: 0.7602108036890646}
- {id: 1, label: BODY, length: 0.02363160819464215, volume: 0.030193373289607604,
  height: 0.7886473429951691}
- {id: 2, label: HEAD, length: 0.07810797973929849, volume: 0.11896415243695581, height: 0.9057971014492756}
- {id: 3, label: LEG_B, length: 0.25869321994065614, volume: 0.236118964152437, height: 0.271848924022837}
- {id: 4, label: LOWBODY, length: 0.07132231754370547, volume: 0.17652380413886692,
  height: 0.6739130434782611}
- {id: 5, label: LEG_A, length: 0.2554837091432908, volume: 0.24301707565305894, height: 0.28997289972899737}
- {id: 6, label: ARM_A, length: 0.16614031610461272, volume: 0.10799502431301596,
  height: 0.8544061302681992}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
