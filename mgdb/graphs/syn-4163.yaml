id: syn-4163
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 720
nodes:
- {id: 0, label: HEAD, length: 0.06548961196316488, volume: 0.11807598823077907, height: 0.7919117647058825}
- {id: 1, label: ARM_A, length: 0.17128525040345471, volume: 0.10310860944096202,
  height: 0.8700980392156864}
- {id: 2, label: ARM_B, length: 0.2008135474650744, volume: 0.11295893565306384, height: 0.7064338235294119}
- {id: 3, label: BODY, length: 0.09628912770142108, volume: 0.1989254189586798, height: 0.6200980392156863}
- {id: 4, label: LEG_A, length: 0.23964991340999267, volume: 0.2286043239094282, height: 0.6088235294117645}
- {id: 5, label: LEG_B, length: 0.22647254905689224, volume: 0.2383267238070871, height: 0.2584558823529412}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
