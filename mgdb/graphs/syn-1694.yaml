id: syn-1694
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.13384694156581498, volume: 0.10057275992622076,
  height: 0.8391812865497076}
- {id: 1, label: LEG_B, length: 0.2166315045472602, volume: 0.23890884380157268, height: 0.4596291866028708}
- {id: 2, label: BODY, length: 0.04669135910589387, volume: 0.03766624599553441, height: 0.7513157894736842}
- {id: 3, label: LOWBODY, length: 0.0642447548658306, volume: 0.139792253179303, height: 0.6776315789473683}
- {id: 4, label: UNLABELED, length: 0.014839567326413844, volume: 0.0033977283758858364,
  height: 0.7807017543859648}
- {id: 5, label: HEAD, length: 0.1390609447855323, volume: 0.12823997670129114, height: 0.9283121597096184}
- {id: 6, label: LEG_A, length: 0.24806477545440428, volume: 0.25550917386661487,
  height: 0.26728586171310625}
- {id: 7, label: ARM_A, length: 0.13662015234884994, volume: 0.09591301815357733,
  height: 0.8374060150375938}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
