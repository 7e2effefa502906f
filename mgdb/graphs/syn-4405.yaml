id: syn-4405
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1770
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1770
nodes:
- {id: 0, label: LOWBODY, length: 0.13576801869715788, volume: 0.35406091370558374,
  height: 0.6285470085470086}
- {id: 1, label: LEG_B, length: 0.2367396447058477, volume: 0.16573604060913705, height: 0.2201375859912445}
- {id: 2, label: LEG_A, length: 0.22391763089976885, volume: 0.16091370558375634,
  height: 0.21459096459096458}
- {id: 3, label: ARM_B, length: 0.15420976813380718, volume: 0.09530456852791878,
  height: 0.7117758784425451}
- {id: 4, label: BODY, length: 0.01594810440613362, volume: 0.013705583756345178,
  height: 0.8062678062678063}
- {id: 5, label: HEAD, length: 0.08252987657204049, volume: 0.1116751269035533, height: 0.9102564102564101}
- {id: 6, label: ARM_A, length: 0.15088695658524423, volume: 0.09860406091370558,
  height: 0.7531623931623932}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
