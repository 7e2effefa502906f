id: syn-4575
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1635
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1635
nodes:
- {id: 0, label: LEG_B, length: 0.23117668212986542, volume: 0.22111502448243273,
  height: 0.27395910322739586}
- {id: 1, label: LOWBODY, length: 0.08751349637703146, volume: 0.19130658878103252,
  height: 0.6969696969696968}
- {id: 2, label: LEG_A, length: 0.2387602744243547, volume: 0.23855338888411645, height: 0.26743626743626736}
- {id: 3, label: ARM_B, length: 0.10368962078089838, volume: 0.09002663001460354,
  height: 0.8551136363636362}
- {id: 4, label: BODY, length: 0.015299240764106622, volume: 0.012541877845545913,
  height: 0.8316498316498314}
- {id: 5, label: HEAD, length: 0.11565628709520258, volume: 0.14629327377373075, height: 0.9312570145903479}
- {id: 6, label: ARM_A, length: 0.16360670275759354, volume: 0.09140108238123872,
  height: 0.7762237762237761}
- {id: 7, label: UNLABELED, length: 0.01382298493882049, volume: 0.0011167425478910745,
  height: 0.9023569023569024}
- {id: 8, label: UNLABELED, length: 0.030474710732126743, volume: 0.007645391289408125,
  height: 0.8919191919191919}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
