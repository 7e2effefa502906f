id: syn-4108
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 780
nodes:
- {id: 0, label: ARM_B, length: 0.1400900117535703, volume: 0.09273486992856181, height: 0.6992753623188407}
- {id: 1, label: HEAD, length: 0.0675519023066322, volume: 0.11821000134789056, height: 0.9130434782608695}
- {id: 2, label: BODY, length: 0.016920515267721734, volume: 0.01105270252055533,
  height: 0.8099838969404187}
- {id: 3, label: LEG_B, length: 0.24901026810867782, volume: 0.2525946893112279, height: 0.3154960981047938}
- {id: 4, label: LOWBODY, length: 0.08610982504817691, volume: 0.17360830300579594,
  height: 0.6808373590982287}
- {id: 5, label: ARM_A, length: 0.19668187438939488, volume: 0.15244642135058634,
  height: 0.7347670250896058}
- {id: 6, label: LEG_A, length: 0.2436356031258263, volume: 0.19935301253538212, height: 0.25042130097741827}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
