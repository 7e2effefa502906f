id: syn-3884
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1380
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1380
nodes:
- {id: 0, label: LEG_B, length: 0.2552005236156987, volume: 0.26243797773903715, height: 0.34999999999999987}
- {id: 1, label: LEG_A, length: 0.2322376597176331, volume: 0.2455411023199678, height: 0.4767543859649123}
- {id: 2, label: LOWBODY, length: 0.062432816863773305, volume: 0.15435161593133967,
  height: 0.775}
- {id: 3, label: BODY, length: 0.015919963684915668, volume: 0.015421751374547404,
  height: 0.8666666666666667}
- {id: 4, label: ARM_A, length: 0.1805698822253793, volume: 0.10392919404586293, height: 0.8023809523809524}
- {id: 5, label: ARM_B, length: 0.16632424843226282, volume: 0.0960171650797908, height: 0.862962962962963}
- {id: 6, label: HEAD, length: 0.08731490546033713, volume: 0.12230119350945419, height: 0.9611111111111108}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
