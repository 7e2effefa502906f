id: syn-1130
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18421366621828597, volume: 0.1063977144835945, height: 0.732394366197183}
- {id: 1, label: LEG_B, length: 0.23373577504483528, volume: 0.22153926067007185,
  height: 0.2746478873239437}
- {id: 2, label: BODY, length: 0.08099282701797732, volume: 0.210804259371483, height: 0.6558098591549295}
- {id: 3, label: HEAD, length: 0.08331654297955329, volume: 0.125183966756125, height: 0.8934859154929576}
- {id: 4, label: LEG_A, length: 0.2348588330881392, volume: 0.23071595532854297, height: 0.26190476190476186}
- {id: 5, label: ARM_A, length: 0.18288235565120894, volume: 0.10535884339018267,
  height: 0.6651522035438437}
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
