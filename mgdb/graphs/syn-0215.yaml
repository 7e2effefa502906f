id: syn-0215
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18781277795858753, volume: 0.15639589169000934,
  height: 0.7289733392252173}
- {id: 1, label: LEG_B, length: 0.23029292355775674, volume: 0.1976346093993153, height: 0.24869916109164278}
- {id: 2, label: LOWBODY, length: 0.0220244348464494, volume: 0.027544351073762838,
  height: 0.5593607305936074}
- {id: 3, label: BODY, length: 0.07620173165663645, volume: 0.16666666666666666, height: 0.684779299847793}
- {id: 4, label: HEAD, length: 0.07523345213270109, volume: 0.1069094304388422, height: 0.9031963470319636}
- {id: 5, label: ARM_A, length: 0.19028249610967446, volume: 0.1467475879240585, height: 0.7330240094270142}
- {id: 6, label: LEG_A, length: 0.2181521837381943, volume: 0.19810146280734517, height: 0.4406963470319635}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
