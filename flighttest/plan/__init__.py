"""From predictions to the test plan (issue 14): what a flight-test team plans with.

- :mod:`flighttest.plan.afm`: the flight-manual expansion of V_MCG / V_MCA over pressure altitude
  and OAT (the campaign's ``afm:`` section, ``afm.csv``, the report's AFM chapter);
- :mod:`flighttest.plan.rules`: the rule set the airplane is certified to (``rules:``): the limits
  the points and the report apply, each with its paragraph;
- :mod:`flighttest.plan.cards`: build-up test cards for the V_MCG points;
- :mod:`flighttest.plan.uncertainty`: Monte Carlo and one-at-a-time sensitivity of V_MCG.
"""
