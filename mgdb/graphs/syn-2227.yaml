id: syn-2227
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.25438452289170954, volume: 0.2209414024975985, height: 0.3949156256848564}
- {id: 1, label: ARM_B, length: 0.13897156745120257, volume: 0.11120963570531296,
  height: 0.7092074592074591}
- {id: 2, label: BODY, length: 0.08023351228225298, volume: 0.16478238380255672, height: 0.6724664224664224}
- {id: 3, label: UNLABELED, length: 0.013167201334143376, volume: 0.006650410108623366,
  height: 0.7692307692307692}
- {id: 4, label: HEAD, length: 0.09752584439379872, volume: 0.14372275179191607, height: 0.8910256410256411}
- {id: 5, label: LEG_A, length: 0.26233119666121213, volume: 0.2592921007906599, height: 0.27653133903133903}
- {id: 6, label: ARM_A, length: 0.15338615498568095, volume: 0.09340131530333261,
  height: 0.7087179487179487}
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
