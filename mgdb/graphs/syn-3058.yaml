id: syn-3058
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16783020392404044, volume: 0.09919073427871408,
  height: 0.7197823552273611}
- {id: 1, label: BODY, length: 0.09129705467566626, volume: 0.20313312049892346, height: 0.6809460062472111}
- {id: 2, label: LEG_B, length: 0.2218050827001794, volume: 0.2438933848095627, height: 0.4178714859437751}
- {id: 3, label: HEAD, length: 0.08351677688615976, volume: 0.12109287994654393, height: 0.9029057406094968}
- {id: 4, label: ARM_A, length: 0.17336571602989484, volume: 0.10520454376716906,
  height: 0.706425702811245}
- {id: 5, label: LEG_A, length: 0.2621851657840594, volume: 0.2274853366990868, height: 0.26189372876119865}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
