id: syn-0183
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16872290153276592, volume: 0.10328532853285328,
  height: 0.6310072416063198}
- {id: 1, label: LEG_B, length: 0.2412643520779377, volume: 0.24752475247524752, height: 0.22641509433962262}
- {id: 2, label: BODY, length: 0.0825363907003788, volume: 0.19404440444044405, height: 0.5719656283566059}
- {id: 3, label: HEAD, length: 0.08311083430715303, volume: 0.11626162616261626, height: 0.7692743764172335}
- {id: 4, label: LEG_A, length: 0.24126435207793773, volume: 0.23769876987698768,
  height: 0.2262225644974971}
- {id: 5, label: ARM_A, length: 0.1831011693038269, volume: 0.10118511851185118, height: 0.8319160997732425}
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
