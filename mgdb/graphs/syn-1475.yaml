id: syn-1475
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.11910777451957139, volume: 0.09846531614487414,
  height: 0.6293260473588344}
- {id: 1, label: LEG_B, length: 0.2835607760145933, volume: 0.2572130141190914, height: 0.23408311094166978}
- {id: 2, label: BODY, length: 0.08118179944103075, volume: 0.13235113566605278, height: 0.5667447306791568}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11348109949063989, volume: 0.17360343769183545,
  height: 0.8515962036238136}
- {id: 4, label: LEG_A, length: 0.2835607760145934, volume: 0.2428483732351135, height: 0.23446435379336636}
- {id: 5, label: ARM_A, length: 0.11910777451957139, volume: 0.09551872314303252,
  height: 0.6293260473588344}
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
