id: syn-1491
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.20511470491200154, volume: 0.18777457010166937,
  height: 0.21479613282891966}
- {id: 1, label: ARM_B, length: 0.19558125607901408, volume: 0.1512489017195933, height: 0.6443119721808247}
- {id: 2, label: LOWBODY, length: 0.01661360254926086, volume: 0.018827664114472197,
  height: 0.4467213114754098}
- {id: 3, label: BODY, length: 0.08378403712997141, volume: 0.2014560060248525, height: 0.5911282545805207}
- {id: 4, label: HEAD, length: 0.07842007395843485, volume: 0.10016317308899209, height: 0.8760245901639345}
- {id: 5, label: LOWBODY, length: 0.01661360254926086, volume: 0.0123007405547885,
  height: 0.4467213114754098}
- {id: 6, label: ARM_A, length: 0.19558125607901408, volume: 0.14785992217898833,
  height: 0.6443119721808246}
- {id: 7, label: LEG_A, length: 0.20829146674304228, volume: 0.18036902221664367,
  height: 0.21479613282891966}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
