id: syn-2668
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19032731330576802, volume: 0.10437017994858613,
  height: 0.7989672364672366}
- {id: 1, label: LEG_B, length: 0.23051907199146332, volume: 0.254293059125964, height: 0.2184480676328502}
- {id: 2, label: LOWBODY, length: 0.04006254854326855, volume: 0.05192802056555271,
  height: 0.44521604938271603}
- {id: 3, label: BODY, length: 0.06304332537719441, volume: 0.13696658097686376, height: 0.5357142857142858}
- {id: 4, label: HEAD, length: 0.07989068809951104, volume: 0.11444730077120824, height: 0.7765522875816994}
- {id: 5, label: LEG_A, length: 0.23592201339884833, volume: 0.24421593830334193,
  height: 0.21814613526570042}
- {id: 6, label: ARM_A, length: 0.1602350392839463, volume: 0.0937789203084833, height: 0.6123084291187738}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
