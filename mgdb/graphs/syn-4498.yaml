id: syn-4498
topology: ARM*2+BODY+HEAD+LEG*2/c4
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3975
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3975
nodes:
- {id: 0, label: HEAD, length: 0.037298062708818074, volume: 0.029650516961462873,
  height: 0.8663194444444445}
- {id: 1, label: HEAD, length: 0.01626739771041613, volume: 0.01811501324446723, height: 0.7916666666666666}
- {id: 2, label: HEAD, length: 0.018965174214131998, volume: 0.018371357771511578,
  height: 0.736111111111111}
- {id: 3, label: HEAD, length: 0.03074373496308844, volume: 0.021874732974450996,
  height: 0.8541666666666667}
- {id: 4, label: HEAD, length: 0.07846520566588655, volume: 0.03742630094847475, height: 0.7703703703703704}
- {id: 5, label: UNLABELED, length: 0.02016796924094995, volume: 0.0006835854054515936,
  height: 0.9710648148148148}
- {id: 6, label: ARM_B, length: 0.11447217348056273, volume: 0.0869862428437153, height: 0.763668430335097}
- {id: 7, label: UNLABELED, length: 0.03541642093498991, volume: 0.00418696060839101,
  height: 0.951388888888889}
- {id: 8, label: UNLABELED, length: 0.008896935234798741, volume: 0.005468683243612749,
  height: 0.6944444444444444}
- {id: 9, label: ARM_A, length: 0.09625907613548405, volume: 0.0868153464923524, height: 0.7711988304093569}
- {id: 10, label: BODY, length: 0.02503440005089624, volume: 0.04135691702982141,
  height: 0.6518518518518518}
- {id: 11, label: UNLABELED, length: 0.030173627706547378, volume: 0.004870546013842605,
  height: 0.9243827160493826}
- {id: 12, label: LOWBODY, length: 0.06681664579892799, volume: 0.19943604204050247,
  height: 0.5284900284900285}
- {id: 13, label: LEG_B, length: 0.04658960886054055, volume: 0.10211056993933179,
  height: 0.4007201646090535}
- {id: 14, label: LEG_A, length: 0.19754600725751637, volume: 0.21806374433905837,
  height: 0.21047008547008547}
- {id: 15, label: LEG_A, length: 0.04058430891772652, volume: 0.02794155344783389,
  height: 0.2926954732510288}
- {id: 16, label: LEG_B, length: 0.13630325111871833, volume: 0.09664188669571906,
  height: 0.18758573388203023}
edges:
- [0, 1]
- [0, 3]
- [0, 6]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 8]
- [3, 9]
- [3, 11]
- [4, 8]
- [5, 11]
- [6, 7]
- [6, 10]
- [6, 12]
- [8, 9]
- [8, 10]
- [9, 10]
- [9, 11]
- [10, 12]
- [12, 13]
- [12, 14]
- [13, 14]
- [13, 15]
- [13, 16]
- [15, 16]
