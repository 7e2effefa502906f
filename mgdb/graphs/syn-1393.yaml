id: syn-1393
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1691432219194006, volume: 0.1056140818775837, height: 0.8123446561723281}
- {id: 1, label: LEG_B, length: 0.24850844743965012, volume: 0.22989731964261903,
  height: 0.24759669125866307}
- {id: 2, label: BODY, length: 0.0836162266857471, volume: 0.2048273103080411, height: 0.6340789837061586}
- {id: 3, label: HEAD, length: 0.08618548987376665, volume: 0.11748233097746368, height: 0.8864954432477217}
- {id: 4, label: LEG_A, length: 0.2434033921620349, volume: 0.24203227096946262, height: 0.2856380708493385}
- {id: 5, label: ARM_A, length: 0.16914322191940054, volume: 0.10014668622482999,
  height: 0.8123446561723281}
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
