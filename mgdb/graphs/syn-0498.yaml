id: syn-0498
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.2015858962653235, volume: 0.10791446208112876, height: 0.8298260381593714}
- {id: 1, label: LEG_A, length: 0.1476573883647629, volume: 0.06845238095238096, height: 0.1099537037037037}
- {id: 2, label: BODY_LEGS, length: 0.22261980693628688, volume: 0.531084656084656,
  height: 0.5141391391391391}
- {id: 3, label: LEG_B, length: 0.1474266737914797, volume: 0.06768077601410934, height: 0.12801932367149757}
- {id: 4, label: BODY, length: 0.021185190065820987, volume: 0.021604938271604937,
  height: 0.7916666666666666}
- {id: 5, label: HEAD, length: 0.08468501219996413, volume: 0.11342592592592592, height: 0.9090608465608466}
- {id: 6, label: ARM_A, length: 0.17484003237636198, volume: 0.089836860670194, height: 0.8454661558109836}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
