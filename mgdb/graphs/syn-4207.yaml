id: syn-4207
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 870
nodes:
- {id: 0, label: ARM_A, length: 0.1582019933953452, volume: 0.11669222903885482, height: 0.6756338899196043}
- {id: 1, label: UNLABELED, length: 0.02383168881934119, volume: 0.0011503067484662577,
  height: 0.4945887445887445}
- {id: 2, label: HEAD, length: 0.08155364739496569, volume: 0.10288854805725972, height: 0.9090909090909091}
- {id: 3, label: ARM_B, length: 0.15455530972749013, volume: 0.09355828220858896,
  height: 0.6669758812615956}
- {id: 4, label: BODY, length: 0.11206068768828124, volume: 0.26482617586912066, height: 0.655844155844156}
- {id: 5, label: UNLABELED, length: 0.019675484345441183, volume: 0.009585889570552147,
  height: 0.7987012987012987}
- {id: 6, label: LEG_A, length: 0.2388514774613595, volume: 0.20398773006134968, height: 0.26623376623376616}
- {id: 7, label: LEG_B, length: 0.21126971116777582, volume: 0.20731083844580778,
  height: 0.3116883116883117}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
