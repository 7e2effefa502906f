id: syn-3072
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03143135996608611, volume: 0.0026311716452561526,
  height: 0.9173838209982789}
- {id: 1, label: ARM_B, length: 0.1535924625839935, volume: 0.09565082804519424, height: 0.8748542557326078}
- {id: 2, label: UNLABELED, length: 0.018681778271619213, volume: 0.0011608110199659496,
  height: 0.9156626506024097}
- {id: 3, label: LEG_B, length: 0.2418270089648271, volume: 0.26837950781612757, height: 0.2739848282016956}
- {id: 4, label: BODY, length: 0.06458228044651462, volume: 0.16607336325646185, height: 0.6814759036144579}
- {id: 5, label: HEAD, length: 0.07925320535925795, volume: 0.1265284011762885, height: 0.8969210174029452}
- {id: 6, label: LEG_A, length: 0.20656350832737597, volume: 0.24175824175824176,
  height: 0.4680460974332111}
- {id: 7, label: ARM_A, length: 0.15359246258399342, volume: 0.094103080018573, height: 0.874854255732608}
- {id: 8, label: UNLABELED, length: 0.0186817782716192, volume: 0.0010834236186348862,
  height: 0.9156626506024097}
- {id: 9, label: UNLABELED, length: 0.031794155224712815, volume: 0.0026311716452561526,
  height: 0.9173838209982789}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
