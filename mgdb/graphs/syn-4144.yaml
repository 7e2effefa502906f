id: syn-4144
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_B, length: 0.18705661540243973, volume: 0.10489510489510491,
  height: 0.748410174880763}
- {id: 1, label: LOWBODY, length: 0.08372686542344716, volume: 0.20266008501302618,
  height: 0.6148648648648648}
- {id: 2, label: LEG_B, length: 0.23608121937823134, volume: 0.23707664884135474,
  height: 0.23873873873873866}
- {id: 3, label: BODY, length: 0.016396054266787898, volume: 0.018785136432195256,
  height: 0.7327327327327327}
- {id: 4, label: HEAD, length: 0.08747137285860511, volume: 0.12532565473741944, height: 0.851051051051051}
- {id: 5, label: LEG_A, length: 0.22423159732511733, volume: 0.2314548196901138, height: 0.2741820768136557}
- {id: 6, label: ARM_A, length: 0.16503627534537135, volume: 0.07980255039078568,
  height: 0.8818433818433818}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
