id: syn-2720
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.11733796209076187, volume: 0.08460586050350803,
  height: 0.7253193960511032}
- {id: 1, label: BODY, length: 0.03614857206277874, volume: 0.01981015270326042, height: 0.7881097560975611}
- {id: 2, label: LOWBODY, length: 0.08096858464384538, volume: 0.13010730499380932,
  height: 0.6775914634146343}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.09665740656906362, volume: 0.19583161370202226,
  height: 0.8956639566395664}
- {id: 4, label: LEG_B, length: 0.2631530549733734, volume: 0.24618241848947583, height: 0.41273712737127366}
- {id: 5, label: ARM_A, length: 0.12195824054408338, volume: 0.08460586050350803,
  height: 0.7253193960511032}
- {id: 6, label: LEG_A, length: 0.28377617911609365, volume: 0.23885678910441596,
  height: 0.27059364933271973}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [4, 6]
