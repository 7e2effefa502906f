id: syn-3074
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03150131347649007, volume: 0.0026023727516264828,
  height: 0.9173838209982789}
- {id: 1, label: ARM_B, length: 0.15393429736113753, volume: 0.09445082280903176,
  height: 0.8748542557326078}
- {id: 2, label: UNLABELED, length: 0.018723356363438914, volume: 0.0011481056257175658,
  height: 0.9156626506024097}
- {id: 3, label: LEG_B, length: 0.20719587317664834, volume: 0.24339839265212396,
  height: 0.4130808950086058}
- {id: 4, label: BODY, length: 0.06729963657089282, volume: 0.1836203597397627, height: 0.6754075124025515}
- {id: 5, label: HEAD, length: 0.07942959097959472, volume: 0.12514351320321468, height: 0.8969210174029452}
- {id: 6, label: LEG_A, length: 0.23739336217641183, volume: 0.2530424799081515, height: 0.2677881336667424}
- {id: 7, label: ARM_A, length: 0.15393429736113753, volume: 0.092920015308075, height: 0.874854255732608}
- {id: 8, label: UNLABELED, length: 0.0187233563634389, volume: 0.001071565250669728,
  height: 0.9156626506024097}
- {id: 9, label: UNLABELED, length: 0.03186491617080922, volume: 0.0026023727516264828,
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
