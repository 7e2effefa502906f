id: syn-0893
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.08565161523116772, volume: 0.02077431539187913,
  height: 0.5899076048329781}
- {id: 1, label: UNLABELED, length: 0.037431344298645294, volume: 0.0051506567087303634,
  height: 0.6824212271973467}
- {id: 2, label: ARM_B, length: 0.08020828943197406, volume: 0.08163790883337625,
  height: 0.7674129353233832}
- {id: 3, label: HEAD, length: 0.06253058368366514, volume: 0.10739119237702807, height: 0.9104477611940299}
- {id: 4, label: LEG_B, length: 0.21070704773790452, volume: 0.2074856210833548, height: 0.38760741745816385}
- {id: 5, label: LOWBODY, length: 0.09232056411691898, volume: 0.18902910121040434,
  height: 0.6742951907131013}
- {id: 6, label: BODY, length: 0.020531707561958015, volume: 0.018370675594471628,
  height: 0.8121890547263682}
- {id: 7, label: ARM_A, length: 0.15718884523411936, volume: 0.09408532921280797,
  height: 0.957435046987286}
- {id: 8, label: LEG_A, length: 0.25343000270364685, volume: 0.27607519958794746,
  height: 0.29104477611940305}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
