id: syn-4406
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1800
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1800
nodes:
- {id: 0, label: ARM_B, length: 0.18700665334824662, volume: 0.07287552554465537,
  height: 0.844877344877345}
- {id: 1, label: BODY, length: 0.03286960821140738, volume: 0.05605809657281182, height: 0.8131313131313131}
- {id: 2, label: HEAD, length: 0.06954641210243212, volume: 0.11670276468339916, height: 0.928210678210678}
- {id: 3, label: BODY_LEGS, length: 0.14972820543968995, volume: 0.3744426041533953,
  height: 0.6165501165501164}
- {id: 4, label: LEG_B, length: 0.21946249206012608, volume: 0.14651547967894, height: 0.2034632034632034}
- {id: 5, label: LEG_A, length: 0.2207255249950404, volume: 0.14243852720091732, height: 0.19924519924519915}
- {id: 6, label: ARM_A, length: 0.12066110384305752, volume: 0.090967002165881, height: 0.7593984962406014}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
