id: syn-2592
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19685923417370435, volume: 0.09284578696343401,
  height: 0.7780239255649093}
- {id: 1, label: LOWBODY, length: 0.06951632493228597, volume: 0.16322204557498673,
  height: 0.6147540983606558}
- {id: 2, label: BODY, length: 0.018294993860991385, volume: 0.020031796502384736,
  height: 0.7459016393442622}
- {id: 3, label: HEAD, length: 0.07740081609932245, volume: 0.11128775834658186, height: 0.8852459016393441}
- {id: 4, label: LEG_B, length: 0.24493849715428131, volume: 0.26634870164281926,
  height: 0.25828779599271406}
- {id: 5, label: ARM_A, length: 0.17129266231823914, volume: 0.06984631690514043,
  height: 0.8852459016393445}
- {id: 6, label: LEG_A, length: 0.22169747146117522, volume: 0.2764175940646529, height: 0.2631812140008861}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
