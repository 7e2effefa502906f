id: syn-4553
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 555
nodes:
- {id: 0, label: ARM_A, length: 0.20690887774512853, volume: 0.14668085454694277,
  height: 0.7485304659498206}
- {id: 1, label: ARM_B, length: 0.14606713378504543, volume: 0.09224850617991323,
  height: 0.777979797979798}
- {id: 2, label: BODY_LEGS, length: 0.18090174650962937, volume: 0.4000163706310878,
  height: 0.52}
- {id: 3, label: LOWBODY, length: 0.019504186583003878, volume: 0.010067938119014488,
  height: 0.7051851851851851}
- {id: 4, label: LOWBODY, length: 0.024836049852791576, volume: 0.027175247605795202,
  height: 0.7484444444444445}
- {id: 5, label: LEG_A, length: 0.15830546710424145, volume: 0.08299909961529017,
  height: 0.15384615384615385}
- {id: 6, label: BODY, length: 0.032784070458761194, volume: 0.041499549807645086,
  height: 0.8124444444444444}
- {id: 7, label: LEG_B, length: 0.149722176025208, volume: 0.08660063845461242, height: 0.16888888888888887}
- {id: 8, label: HEAD, length: 0.0809702919361905, volume: 0.11271179503969878, height: 0.9199999999999998}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 6]
- [1, 8]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [4, 6]
- [5, 7]
- [6, 8]
