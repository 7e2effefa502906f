id: syn-0123
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16578632257218062, volume: 0.0986159169550173, height: 0.7591324200913243}
- {id: 1, label: LEG_B, length: 0.23598990689666713, volume: 0.24819125511167034,
  height: 0.40663951622855743}
- {id: 2, label: BODY, length: 0.08701112627008242, volume: 0.2013211701793017, height: 0.692066210045662}
- {id: 3, label: HEAD, length: 0.07607589810088086, volume: 0.10317709971689211, height: 0.9099804305283757}
- {id: 4, label: LEG_A, length: 0.26935042358800826, volume: 0.2514941805599245, height: 0.26900933095096274}
- {id: 5, label: ARM_A, length: 0.16578632257218068, volume: 0.09720037747719408,
  height: 0.7591324200913243}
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
