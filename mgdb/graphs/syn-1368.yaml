id: syn-1368
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 0
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17590130138000595, volume: 0.10418031712750624,
  height: 0.8177777777777777}
- {id: 1, label: BODY, length: 0.07564902383671951, volume: 0.20036692438736733, height: 0.6727777777777778}
- {id: 2, label: LEG_B, length: 0.2567240333966831, volume: 0.24282531778272837, height: 0.2637037037037037}
- {id: 3, label: UNLABELED, length: 0.01344391445623135, volume: 0.008124754291704889,
  height: 0.7866666666666666}
- {id: 4, label: HEAD, length: 0.08232838381846933, volume: 0.12724413576202334, height: 0.8999999999999999}
- {id: 5, label: ARM_A, length: 0.13828578032005268, volume: 0.0836063425501245, height: 0.841111111111111}
- {id: 6, label: LEG_A, length: 0.21504593809208045, volume: 0.23181758616170886,
  height: 0.2801033591731266}
- {id: 7, label: UNLABELED, length: 0.0426216246997576, volume: 0.0018346219368365877,
  height: 0.8948148148148146}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 7]
