id: syn-0994
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2702550959609409, volume: 0.10808108353786021, height: 0.8450216450216451}
- {id: 1, label: HEAD, length: 0.12209354862387584, volume: 0.14389600945368605, height: 0.884873949579832}
- {id: 2, label: BODY_LEGS, length: 0.3415611613119924, volume: 0.6385783110626307,
  height: 0.3648148148148148}
- {id: 3, label: ARM_A, length: 0.26609019410319085, volume: 0.10944459594582312,
  height: 0.8450216450216451}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
