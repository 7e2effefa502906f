id: syn-0625
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.18554780376972888, volume: 0.11298315163528246,
  height: 0.8058371735791092}
- {id: 1, label: LEG_B, length: 0.2474103493473531, volume: 0.21902874132804756, height: 0.28571428571428575}
- {id: 2, label: BODY, length: 0.08313645284924127, volume: 0.20724589802885143, height: 0.6791666666666667}
- {id: 3, label: HEAD_UPARM, length: 0.22903180165243633, volume: 0.22717762360973456,
  height: 0.9488095238095238}
- {id: 4, label: LEG_A, length: 0.2548735923812404, volume: 0.23356458539808392, height: 0.27460317460317446}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
