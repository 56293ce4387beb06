# A base case with a typo (mas for mass), for the campaign reader's tests: the error must
# point into this file.
floatsweep: 1
name: bad-base
environment:
  water_depth: 100
bodies:
  - name: fpso
    mas: 2.543e8
analysis:
  type: static
