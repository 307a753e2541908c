# The manoeuvre table: every row's spec text round-trips through ManoeuvreSpec::Parse.
shipfit_add_test(manoeuvres_test SOURCES manoeuvre_table_test.cc DEPS shipfit::manoeuvres)
