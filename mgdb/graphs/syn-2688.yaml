id: syn-2688
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18704869574694075, volume: 0.09422164726175075,
  height: 0.8623417721518986}
- {id: 1, label: BODY, length: 0.08354943734377845, volume: 0.21021992238033635, height: 0.696698932737652}
- {id: 2, label: HEAD, length: 0.06916177922759797, volume: 0.11578266494178524, height: 0.9105485232067511}
- {id: 3, label: LEG_B, length: 0.2338696112353819, volume: 0.26714100905562743, height: 0.42719174871073595}
- {id: 4, label: ARM_A, length: 0.18459251589824835, volume: 0.09023285899094438,
  height: 0.8620253164556961}
- {id: 5, label: LEG_A, length: 0.24177796054805253, volume: 0.22240189736955582,
  height: 0.2684702573012327}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
