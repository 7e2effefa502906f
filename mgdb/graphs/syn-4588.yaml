id: syn-4588
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2355
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2355
nodes:
- {id: 0, label: LEG_A, length: 0.21399060290201155, volume: 0.13561885555835643,
  height: 0.20992063492063495}
- {id: 1, label: BODY_LEGS, length: 0.16217655957332697, volume: 0.3662717418704311,
  height: 0.6251714677640603}
- {id: 2, label: LEG_B, length: 0.21074530454465698, volume: 0.14746659944542476,
  height: 0.22348484848484854}
- {id: 3, label: ARM_A, length: 0.15345403446415914, volume: 0.10839425258381648,
  height: 0.874597423510467}
- {id: 4, label: BODY, length: 0.037621266852430044, volume: 0.05302075455844047,
  height: 0.830246913580247}
- {id: 5, label: HEAD, length: 0.05255494473428763, volume: 0.10587345601209983, height: 0.9365740740740741}
- {id: 6, label: ARM_B, length: 0.16945728692912762, volume: 0.08335433997143098,
  height: 0.8557407407407407}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
