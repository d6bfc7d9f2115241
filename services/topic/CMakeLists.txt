# tiki-topic: a command-line tool to list, echo and time the topics of the table.
tiki_service(topic SOURCES src/topic.cpp LIBS tiki::idl fmt::fmt)
