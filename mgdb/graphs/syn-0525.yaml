id: syn-0525
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.15505646214394442, volume: 0.09811277853569804,
  height: 0.8694835680751176}
- {id: 1, label: LEG_B, length: 0.2601613960533952, volume: 0.2664847658026376, height: 0.27758215962441324}
- {id: 2, label: BODY, length: 0.0733433732888351, volume: 0.1663256025466121, height: 0.7051643192488263}
- {id: 3, label: HEAD, length: 0.1395731518734845, volume: 0.12437471577989995, height: 0.9502012072434609}
- {id: 4, label: LEG_A, length: 0.2138304398345854, volume: 0.2449977262391996, height: 0.4665492957746479}
- {id: 5, label: ARM_A, length: 0.1580351768057553, volume: 0.09970441109595271, height: 0.8700590640617902}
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
