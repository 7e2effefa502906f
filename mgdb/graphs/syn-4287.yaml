id: syn-4287
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 360
nodes:
- {id: 0, label: UNLABELED, length: 0.027115203682917324, volume: 0.0009214163485586415,
  height: 0.49396135265700486}
- {id: 1, label: ARM_B, length: 0.15899249887180603, volume: 0.11267605633802816,
  height: 0.6549919484702094}
- {id: 2, label: UNLABELED, length: 0.01737202938503333, volume: 0.009609056206397262,
  height: 0.7842190016103061}
- {id: 3, label: BODY, length: 0.07830637569318302, volume: 0.15084901934974332, height: 0.6811594202898551}
- {id: 4, label: LEG_B, length: 0.2632002948697776, volume: 0.25852310122416744, height: 0.2718966603654694}
- {id: 5, label: HEAD_UPARM, length: 0.09311459560147077, volume: 0.15440305383704095,
  height: 0.9051069703243616}
- {id: 6, label: ARM_A, length: 0.11733867279195741, volume: 0.08161116230090826,
  height: 0.7142130689041443}
- {id: 7, label: LEG_A, length: 0.24456032910385453, volume: 0.23140713439515598,
  height: 0.30434782608695654}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 7]
- [5, 6]
