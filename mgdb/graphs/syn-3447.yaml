id: syn-3447
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19300428500164404, volume: 0.11361059729100781,
  height: 0.8053753475440223}
- {id: 1, label: LEG_B, length: 0.23297109112753583, volume: 0.2460170654573662, height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.06681684851309977, volume: 0.1675517632316964, height: 0.6633593196314671}
- {id: 3, label: HEAD, length: 0.08451138108208063, volume: 0.1238140700519124, height: 0.8909321496512366}
- {id: 4, label: LEG_A, length: 0.23260989483466996, volume: 0.23694731189211765,
  height: 0.26756080927483517}
- {id: 5, label: ARM_A, length: 0.1900864994409697, volume: 0.11205919207589951, height: 0.8069118579581485}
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
