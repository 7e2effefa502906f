id: syn-1267
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1502500379793371, volume: 0.10902591599642537, height: 0.8341995841995843}
- {id: 1, label: LEG_B, length: 0.22227292924238168, volume: 0.22457551385165325,
  height: 0.4516358463726886}
- {id: 2, label: BODY, length: 0.06899641243867939, volume: 0.12243074173369078, height: 0.668918918918919}
- {id: 3, label: UNLABELED, length: 0.014496522628639215, volume: 0.005987488829311886,
  height: 0.7702702702702702}
- {id: 4, label: LOWBODY, length: 0.02056850361928833, volume: 0.027524575513851655,
  height: 0.5675675675675675}
- {id: 5, label: HEAD, length: 0.08854452712147214, volume: 0.13324396782841824, height: 0.891891891891892}
- {id: 6, label: ARM_A, length: 0.1950717775761002, volume: 0.16201966041108132, height: 0.725929054054054}
- {id: 7, label: LEG_A, length: 0.23979928939410186, volume: 0.21519213583556748,
  height: 0.26504914004914004}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
