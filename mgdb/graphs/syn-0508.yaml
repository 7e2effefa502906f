id: syn-0508
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17802356750280715, volume: 0.10769750168804859,
  height: 0.8480697384806974}
- {id: 1, label: LEG_B, length: 0.26801900984021093, volume: 0.26356065721359434,
  height: 0.26997716894977175}
- {id: 2, label: BODY, length: 0.07106009395038858, volume: 0.15586315552554578, height: 0.6790606653620351}
- {id: 3, label: HEAD, length: 0.08458503417681433, volume: 0.12266486608147646, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.22028872702697208, volume: 0.24139095205941924,
  height: 0.4537671232876712}
- {id: 5, label: ARM_A, length: 0.17802356750280712, volume: 0.10882286743191535,
  height: 0.8480697384806974}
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
