id: syn-0142
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17114559309306906, volume: 0.10470289164283444,
  height: 0.8388059701492537}
- {id: 1, label: LEG_B, length: 0.2459565931379937, volume: 0.23721004130918333, height: 0.2411626080125687}
- {id: 2, label: BODY, length: 0.08159833355396535, volume: 0.20527486495074673, height: 0.6054104477611941}
- {id: 3, label: HEAD, length: 0.08447006020657419, volume: 0.11280584683825866, height: 0.8572761194029851}
- {id: 4, label: LEG_A, length: 0.24185200558994813, volume: 0.242294248490626, height: 0.24982231698649607}
- {id: 5, label: ARM_A, length: 0.17497741441844963, volume: 0.0977121067683508, height: 0.6807036247334757}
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
