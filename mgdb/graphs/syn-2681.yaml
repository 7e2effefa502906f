id: syn-2681
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16193536948999981, volume: 0.09842015371477371,
  height: 0.7838519764507991}
- {id: 1, label: BODY, length: 0.08825195482035615, volume: 0.20014944491887277, height: 0.6897018970189702}
- {id: 2, label: HEAD, length: 0.0776875846383843, volume: 0.10802732707087959, height: 0.9077743902439025}
- {id: 3, label: LEG_B, length: 0.24693045643708048, volume: 0.25202818104184455,
  height: 0.4124661246612466}
- {id: 4, label: LEG_A, length: 0.2662822266767828, volume: 0.24637062339880447, height: 0.27059364933271973}
- {id: 5, label: ARM_A, length: 0.1589124079373963, volume: 0.09500426985482494, height: 0.7838519764507991}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
