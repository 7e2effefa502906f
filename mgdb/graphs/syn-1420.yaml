id: syn-1420
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: LEG_B, length: 0.24763103235443026, volume: 0.23104838709677422,
  height: 0.24081322026527505}
- {id: 1, label: ARM_B, length: 0.17569926902602803, volume: 0.10282258064516131,
  height: 0.8376919883769198}
- {id: 2, label: LOWBODY, length: 0.07831862408803392, volume: 0.20456989247311833,
  height: 0.6159011549825409}
- {id: 3, label: BODY, length: 0.013637695341625412, volume: 0.016263440860215056,
  height: 0.7397260273972603}
- {id: 4, label: HEAD, length: 0.08192113686265212, volume: 0.11276881720430108, height: 0.863013698630137}
- {id: 5, label: LEG_A, length: 0.2425440016251057, volume: 0.24489247311827958, height: 0.27812370278123705}
- {id: 6, label: ARM_A, length: 0.16024824070212446, volume: 0.08763440860215055,
  height: 0.6859099804305283}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
