id: syn-2682
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1729966805771372, volume: 0.09358864027538726, height: 0.823529411764706}
- {id: 1, label: LEG_B, length: 0.25087715106069036, volume: 0.2619406196213425, height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.07343266200310959, volume: 0.19040447504302924, height: 0.6792717086834735}
- {id: 3, label: HEAD, length: 0.08177969940012422, volume: 0.11015490533562822, height: 0.8981481481481483}
- {id: 4, label: LEG_A, length: 0.2508771510606903, volume: 0.2509681583476764, height: 0.27050264550264547}
- {id: 5, label: ARM_A, length: 0.17003665589824815, volume: 0.09294320137693632,
  height: 0.8238795518207283}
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
