id: syn-0850
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11247624446111398, volume: 0.10479896238651101,
  height: 0.7219983883964544}
- {id: 1, label: LEG_B, length: 0.29443424686639325, volume: 0.2393428447903156, height: 0.2567004169148302}
- {id: 2, label: BODY, length: 0.08465063344203065, volume: 0.13238218763510592, height: 0.6584474885844751}
- {id: 3, label: HEAD_UPARM, length: 0.10534122026676077, volume: 0.19221789883268484,
  height: 0.895738203957382}
- {id: 4, label: LEG_A, length: 0.2906214105025874, volume: 0.2294855166450497, height: 0.2567004169148302}
- {id: 5, label: ARM_A, length: 0.11247624446111396, volume: 0.10177258971033289,
  height: 0.7219983883964544}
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
