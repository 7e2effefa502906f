id: syn-0538
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1956356348057708, volume: 0.09976846979583245, height: 0.7922794117647057}
- {id: 1, label: LEG_B, length: 0.2224974952995391, volume: 0.254051778572932, height: 0.22497106481481483}
- {id: 2, label: BODY, length: 0.06797758535760458, volume: 0.16701747000631445, height: 0.5316506410256409}
- {id: 3, label: HEAD, length: 0.08930353005870417, volume: 0.11660703009892655, height: 0.7724609375}
- {id: 4, label: LEG_A, length: 0.22316694781393787, volume: 0.2678383498210903, height: 0.2307150900900901}
- {id: 5, label: ARM_A, length: 0.2014188066644435, volume: 0.09471690170490424, height: 0.5816532258064515}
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
