id: syn-0981
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17857807160650954, volume: 0.11233442284534664,
  height: 0.6393034825870647}
- {id: 1, label: HEAD, length: 0.08371522456111771, volume: 0.14329950111818338, height: 0.8871268656716417}
- {id: 2, label: BODY, length: 0.07695028638602079, volume: 0.16144847755031824, height: 0.6496090973702913}
- {id: 3, label: LEG_B, length: 0.26532979998290585, volume: 0.26397729227593325,
  height: 0.26732192695061274}
- {id: 4, label: ARM_A, length: 0.15560285353468853, volume: 0.10880784448649579,
  height: 0.6489552238805969}
- {id: 5, label: LEG_A, length: 0.2398237639287576, volume: 0.21013246172372266, height: 0.2695496874601352}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
