id: syn-3396
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1889527645398901, volume: 0.1133642216739876, height: 0.8330084470435347}
- {id: 1, label: LEG_B, length: 0.21839541259460404, volume: 0.23900355015343885,
  height: 0.27858293075684387}
- {id: 2, label: BODY, length: 0.07068095812679699, volume: 0.1705878813406342, height: 0.6489197530864198}
- {id: 3, label: HEAD, length: 0.09773729734660068, volume: 0.1265419098622059, height: 0.8820987654320988}
- {id: 4, label: LEG_A, length: 0.23528080285221814, volume: 0.23822131295505147,
  height: 0.2505446623093681}
- {id: 5, label: ARM_A, length: 0.1889527645398901, volume: 0.11228112401468199, height: 0.8330084470435347}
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
