id: syn-3535
topology: ARM*2+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: mix
  name: rest+legs_together+rest+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: legs_together
  left_arm_pose: rest
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.21836430627301687, volume: 0.10130482058716926,
  height: 0.8179001721170395}
- {id: 1, label: BODY_LEGS, length: 0.3749951324688229, volume: 0.6573637791470339,
  height: 0.3573706591070163}
- {id: 2, label: HEAD, length: 0.11043090453460962, volume: 0.13096532560106317, height: 0.8909321496512366}
- {id: 3, label: ARM_A, length: 0.2082950802547021, volume: 0.10788933188353268, height: 0.7541594951233502}
- {id: 4, label: UNLABELED, length: 0.03717892130475539, volume: 0.0011477588498248158,
  height: 0.6395582329317269}
- {id: 5, label: UNLABELED, length: 0.05073565516409311, volume: 0.0013289839313761025,
  height: 0.61285140562249}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
