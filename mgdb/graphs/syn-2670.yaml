id: syn-2670
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1817286777224733, volume: 0.11093247588424436, height: 0.8291139240506329}
- {id: 1, label: LEG_B, length: 0.2592091566183091, volume: 0.24287245444801714, height: 0.24848651623555304}
- {id: 2, label: LOWBODY, length: 0.07375114889828407, volume: 0.17234726688102894,
  height: 0.6012658227848101}
- {id: 3, label: BODY, length: 0.0159459540385018, volume: 0.026259378349410504, height: 0.7151898734177214}
- {id: 4, label: LEG_A, length: 0.23829825114182882, volume: 0.25209003215434084,
  height: 0.26555346081335857}
- {id: 5, label: HEAD, length: 0.0800429747592593, volume: 0.11350482315112541, height: 0.8354430379746836}
- {id: 6, label: ARM_A, length: 0.15102383682134346, volume: 0.0819935691318328, height: 0.689170182841069}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
