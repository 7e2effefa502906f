id: syn-3949
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3240
nodes:
- {id: 0, label: LEG_B, length: 0.2438435512738212, volume: 0.20057757941716986, height: 0.2906846240179573}
- {id: 1, label: LOWBODY, length: 0.09818171396756617, volume: 0.2659490679968496,
  height: 0.7493686868686869}
- {id: 2, label: LEG_A, length: 0.22102519499781523, volume: 0.19755841428196377,
  height: 0.42765492765492763}
- {id: 3, label: BODY, length: 0.015775296564677188, volume: 0.0156208978734576, height: 0.8787878787878787}
- {id: 4, label: ARM_A, length: 0.18525732053941574, volume: 0.10698346022578105,
  height: 0.874526515151515}
- {id: 5, label: ARM_B, length: 0.1608285262414255, volume: 0.10606458388028353, height: 0.8071095571095572}
- {id: 6, label: HEAD, length: 0.07508839641527917, volume: 0.10724599632449461, height: 0.9638694638694638}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
