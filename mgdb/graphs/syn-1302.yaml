id: syn-1302
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arm_on_body_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.197128140490504, volume: 0.09666754826765404, height: 0.7357954545454546}
- {id: 1, label: LEG_B, length: 0.2584701148464308, volume: 0.23710658555937578, height: 0.2631857937980387}
- {id: 2, label: LOWBODY, length: 0.07721827507126085, volume: 0.1750859560962708,
  height: 0.6688311688311689}
- {id: 3, label: BODY, length: 0.019190914078543512, volume: 0.020232742660671776,
  height: 0.7857142857142857}
- {id: 4, label: HEAD_UPARM, length: 0.08052959110889629, volume: 0.14824120603015073,
  height: 0.9025974025974025}
- {id: 5, label: LEG_A, length: 0.2547228557821395, volume: 0.22718857445120336, height: 0.2631857937980387}
- {id: 6, label: ARM_A, length: 0.11274010862222511, volume: 0.09547738693467335,
  height: 0.7220779220779221}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
