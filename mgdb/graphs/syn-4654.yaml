id: syn-4654
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_B, length: 0.16565462382133786, volume: 0.13200201859995675,
  height: 0.824774774774775}
- {id: 1, label: BODY, length: 0.019527612687303818, volume: 0.0119674140292697, height: 0.7922297297297296}
- {id: 2, label: HEAD, length: 0.0765096309364404, volume: 0.11433926897844424, height: 0.9058558558558557}
- {id: 3, label: ARM_A, length: 0.21566790258782392, volume: 0.14440198976281451,
  height: 0.7085463842220598}
- {id: 4, label: LOWBODY, length: 0.02773064570405081, volume: 0.03424410640905486,
  height: 0.7364864864864864}
- {id: 5, label: LOWBODY, length: 0.045862630162214445, volume: 0.07166029846442218,
  height: 0.6486486486486487}
- {id: 6, label: LEG_B, length: 0.22708474902759465, volume: 0.24389013048806865,
  height: 0.5456885456885457}
- {id: 7, label: LEG_A, length: 0.22196220507323403, volume: 0.24749477326796918,
  height: 0.29083431257344294}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
