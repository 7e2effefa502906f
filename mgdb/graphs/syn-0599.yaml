id: syn-0599
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1089712497425397, volume: 0.10933715040739925, height: 0.723458904109589}
- {id: 1, label: LEG_B, length: 0.2752244355664889, volume: 0.23353886809072893, height: 0.40367765025299274}
- {id: 2, label: BODY, length: 0.07858717147589425, volume: 0.12001761726491963, height: 0.6647640791476408}
- {id: 3, label: HEAD_UPARM, length: 0.11754160747211348, volume: 0.18993613741466636,
  height: 0.882800608828006}
- {id: 4, label: LEG_A, length: 0.31070428600042393, volume: 0.2459810614402114, height: 0.263285728164772}
- {id: 5, label: ARM_A, length: 0.10897124974253972, volume: 0.10118916538207443,
  height: 0.723458904109589}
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
