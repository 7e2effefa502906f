id: syn-0157
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1850337873153307, volume: 0.10003190810465858, height: 0.8645833333333334}
- {id: 1, label: BODY, length: 0.07911749233906051, volume: 0.202297383535418, height: 0.6894409937888201}
- {id: 2, label: HEAD, length: 0.09450049072320867, volume: 0.11614550095724314, height: 0.9267734553775743}
- {id: 3, label: LEG_B, length: 0.22774751549185748, volume: 0.26005105296745373,
  height: 0.42971014492753623}
- {id: 4, label: ARM_A, length: 0.18193348865575437, volume: 0.0962029355456286, height: 0.8641304347826086}
- {id: 5, label: LEG_A, length: 0.23166722547478824, volume: 0.22527121888959797,
  height: 0.27729468599033813}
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
