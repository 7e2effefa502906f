id: syn-0118
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19436363620082278, volume: 0.0979281562080787, height: 0.6491228070175438}
- {id: 1, label: LEG_B, length: 0.2414064145049959, volume: 0.258607840214637, height: 0.2442289935364727}
- {id: 2, label: BODY, length: 0.07611835335510762, volume: 0.19868832911015052, height: 0.5976608187134502}
- {id: 3, label: HEAD, length: 0.0808877940814279, volume: 0.10642420629005812, height: 0.8760233918128657}
- {id: 4, label: LEG_A, length: 0.23401240617178662, volume: 0.24400059621404083,
  height: 0.2442289935364727}
- {id: 5, label: ARM_A, length: 0.17321139568585914, volume: 0.09435087196303472,
  height: 0.6725146198830411}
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
