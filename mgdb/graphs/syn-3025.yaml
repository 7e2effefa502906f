id: syn-3025
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.18020159847601022, volume: 0.11033956505150706,
  height: 0.8521654184304789}
- {id: 1, label: LEG_B, length: 0.22343935205344267, volume: 0.24067149942769936,
  height: 0.46839532041208315}
- {id: 2, label: BODY, length: 0.07764139899858553, volume: 0.16673025562762303, height: 0.6869832270257502}
- {id: 3, label: HEAD, length: 0.07971612028378532, volume: 0.11758870660053415, height: 0.9029057406094968}
- {id: 4, label: ARM_A, length: 0.18316063790019949, volume: 0.10888973674170165,
  height: 0.8518397915988278}
- {id: 5, label: LEG_A, length: 0.2558408922879768, volume: 0.25578023655093474, height: 0.26786390846404484}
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
