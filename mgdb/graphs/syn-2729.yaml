id: syn-2729
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: lunge_l
nodes:
- {id: 0, label: LOWBODY, length: 0.04331768268910263, volume: 0.09643112792719093,
  height: 0.6071071071071069}
- {id: 1, label: ARM_C, length: 0.3020962525029903, volume: 0.20278147049800593, height: 0.7780938833570412}
- {id: 2, label: LEG_B, length: 0.23434157710092515, volume: 0.23151651498108192,
  height: 0.26537406972189576}
- {id: 3, label: UNLABELED, length: 0.01949423106819596, volume: 0.0012271193373555578,
  height: 0.654054054054054}
- {id: 4, label: LOWBODY, length: 0.03064942874334366, volume: 0.031700582881685244,
  height: 0.6469594594594594}
- {id: 5, label: BODY, length: 0.02756900596467766, volume: 0.022497187851518562,
  height: 0.8496621621621621}
- {id: 6, label: LOWBODY, length: 0.02910921735401064, volume: 0.04877799365988343,
  height: 0.7046332046332046}
- {id: 7, label: HEAD, length: 0.0424426028648746, volume: 0.09653338787197055, height: 0.9256756756756757}
- {id: 8, label: LOWBODY, length: 0.029987012338604842, volume: 0.020042949176807445,
  height: 0.8088803088803087}
- {id: 9, label: UNLABELED, length: 0.025576321825700746, volume: 0.0020451988955925964,
  height: 0.6734234234234234}
- {id: 10, label: LEG_A, length: 0.21541666754757388, volume: 0.24644646691890787,
  height: 0.283592102741039}
edges:
- [0, 2]
- [0, 4]
- [0, 6]
- [0, 10]
- [1, 6]
- [1, 8]
- [2, 10]
- [3, 4]
- [3, 9]
- [4, 6]
- [4, 9]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 8]
