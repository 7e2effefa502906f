id: syn-2652
topology: ARM*2+BODY+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.015768531490123094, volume: 0.0007501071581654522,
  height: 0.6320987654320986}
- {id: 1, label: UNLABELED, length: 0.025838213827849073, volume: 0.0009644234890698671,
  height: 0.6438271604938272}
- {id: 2, label: ARM_B, length: 0.15808650503826346, volume: 0.10308615516502358,
  height: 0.7671075837742506}
- {id: 3, label: LEG_B, length: 0.23787491230273677, volume: 0.2507501071581655, height: 0.29638028050726467}
- {id: 4, label: BODY, length: 0.07116807269756478, volume: 0.16941705957993997, height: 0.6977880658436214}
- {id: 5, label: HEAD, length: 0.06886890615919457, volume: 0.1135876553793399, height: 0.9066358024691359}
- {id: 6, label: LEG_A, length: 0.24373360998651616, volume: 0.26114444920702956,
  height: 0.2816555872111427}
- {id: 7, label: ARM_A, length: 0.15780497102463628, volume: 0.09933561937419631,
  height: 0.7679306290417403}
- {id: 8, label: UNLABELED, length: 0.020856277473115702, volume: 0.0009644234890698671,
  height: 0.6306584362139918}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
