id: syn-0158
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19724454890452664, volume: 0.09909473003556418,
  height: 0.8244239631336405}
- {id: 1, label: BODY, length: 0.07841254832055235, volume: 0.19851277077271257, height: 0.6382488479262675}
- {id: 2, label: HEAD, length: 0.07679745467137368, volume: 0.11121888134497251, height: 0.886021505376344}
- {id: 3, label: LEG_B, length: 0.23404264599579905, volume: 0.2581635952150016, height: 0.2671629445822993}
- {id: 4, label: ARM_A, length: 0.1944525902384499, volume: 0.09473003556417718, height: 0.8239631336405528}
- {id: 5, label: LEG_A, length: 0.21905021186929832, volume: 0.23827998706757192,
  height: 0.2639653815892997}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
