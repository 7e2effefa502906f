id: syn-1068
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+legs_together+t_pose+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: legs_together
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2452738513612539, volume: 0.10614921141236931, height: 0.8095034246575342}
- {id: 1, label: BODY_LEGS, length: 0.3813304446482433, volume: 0.6484139642034379,
  height: 0.3701033405431386}
- {id: 2, label: UNLABELED, length: 0.0196777975647086, volume: 0.005936558568137515,
  height: 0.7671232876712328}
- {id: 3, label: HEAD, length: 0.1247701635489166, volume: 0.13343965975544922, height: 0.8904109589041096}
- {id: 4, label: ARM_A, length: 0.22894774287687777, volume: 0.10606060606060605,
  height: 0.8381849315068493}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
