id: syn-4455
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.1417551634557478, volume: 0.08412211705105986, height: 0.7174145299145299}
- {id: 1, label: BODY, length: 0.022326302664472157, volume: 0.02732968937475003,
  height: 0.7873931623931624}
- {id: 2, label: HEAD, length: 0.07899187200281965, volume: 0.11105185975203306, height: 0.9038461538461537}
- {id: 3, label: LOWBODY, length: 0.082430370876234, volume: 0.19290761231835754,
  height: 0.6666666666666665}
- {id: 4, label: LEG_B, length: 0.2643027006392172, volume: 0.2461005199306759, height: 0.27679843304843305}
- {id: 5, label: ARM_A, length: 0.17047739709802695, volume: 0.10065324623383548,
  height: 0.6894078144078143}
- {id: 6, label: LEG_A, length: 0.23971619326348234, volume: 0.23783495533928808,
  height: 0.2821462488129154}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
