id: syn-1892
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r+t_pose+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
  left_arm_pose: t_pose
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.195512891615809, volume: 0.10653354013183404, height: 0.8323529411764706}
- {id: 1, label: LEG_B, length: 0.22706293016565118, volume: 0.23836758433501354,
  height: 0.4109625668449198}
- {id: 2, label: BODY, length: 0.07977286173316564, volume: 0.17157813105854983, height: 0.6183823529411765}
- {id: 3, label: HEAD, length: 0.07589372259413212, volume: 0.11952307095773554, height: 0.8169117647058823}
- {id: 4, label: LEG_A, length: 0.2600098028367485, volume: 0.25426521907716165, height: 0.23898500576701268}
- {id: 5, label: ARM_A, length: 0.16174779105449355, volume: 0.10973245443970531,
  height: 0.7678200692041525}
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
